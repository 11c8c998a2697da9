// The benches' figures: the per-phase table adds up to the timed wall time,
// the colloid phases appear only with colloids and take time there, and the
// memory bench measures a bandwidth.
#include <catch2/catch.hpp>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "TestSupport.h"

namespace {

struct PhaseRow {
  std::string name;
  double ms = 0.0, share = 0.0;
};

// The rows of the table "phase (per collision step) ms/step share".
std::vector<PhaseRow> phaseRows(const std::string& out, double& totalMs) {
  std::vector<PhaseRow> rows;
  std::istringstream in(out);
  std::string line;
  bool inTable = false;
  totalMs = -1.0;
  const std::regex row(R"(^  (.*\S)\s+([0-9.]+)\s+([0-9.]+) %$)");
  while (std::getline(in, line)) {
    if (line.rfind("phase (per collision step)", 0) == 0) inTable = true;
    if (!inTable) continue;
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    if (m[1] == "total") {
      totalMs = std::stod(m[2]);
      break;
    }
    rows.push_back({m[1], std::stod(m[2]), std::stod(m[3])});
  }
  return rows;
}

double phaseMs(const std::vector<PhaseRow>& rows, const std::string& name) {
  for (const PhaseRow& r : rows)
    if (r.name == name) return r.ms;
  FAIL("no phase '" << name << "'");
  return 0.0;
}

void checkTableAddsUp(const std::vector<PhaseRow>& rows, double totalMs) {
  REQUIRE(totalMs > 0.0);
  double ms = 0.0, share = 0.0;
  for (const PhaseRow& r : rows) {
    ms += r.ms;
    share += r.share;
  }
  CHECK(ms == Approx(totalMs).epsilon(0.01));
  CHECK(share == Approx(100.0).margin(0.6));
}

}  // namespace

TEST_CASE("bench srd prints a per-phase table that adds up to the step time", "[bench]") {
  std::string out;
  REQUIRE(clogsim::test::runClogsim("bench srd -t 2 --steps 60 --warmup 5 --set box.lx=30 --set box.ly=60", &out) == 0);
  double total;
  const auto rows = phaseRows(out, total);
  INFO(out);
  REQUIRE(rows.size() >= 5);
  checkTableAddsUp(rows, total);
  CHECK(phaseMs(rows, "stream + cell sums (fused)") > 0.0);
  CHECK(phaseMs(rows, "rotate particles") > 0.0);
  CHECK(phaseMs(rows, "virtual wall particles") > 0.0);  // walls in x by default
  CHECK(phaseMs(rows, "sort") > 0.0);                    // every 20 steps by default
  for (const PhaseRow& r : rows) CHECK(r.name.find("colloid") == std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex(R"(bytes moved per particle-step: ([0-9.]+))")));
  CHECK(std::stod(m[1]) > 100.0);  // at least the particle arrays of two passes
  REQUIRE(std::regex_search(out, m, std::regex(R"(triad bandwidth from memory \(([0-9.]+) GB/s)")));
  CHECK(std::stod(m[1]) > 0.5);
}

TEST_CASE("bench srd without walls has no virtual particles", "[bench]") {
  std::string out;
  REQUIRE(clogsim::test::runClogsim("bench srd -t 1 --steps 40 --warmup 5 --set box.lx=30 --set box.ly=60 "
                           "--set box.x_boundary=periodic",
                           &out) == 0);
  double total;
  const auto rows = phaseRows(out, total);
  INFO(out);
  checkTableAddsUp(rows, total);
  CHECK(phaseMs(rows, "virtual wall particles") == 0.0);
}

TEST_CASE("bench colloids splits the MD into its phases", "[bench][colloids]") {
  std::string out;
  REQUIRE(clogsim::test::runClogsim("bench colloids -t 2 --steps 30 --warmup 5 --set box.lx=40 --set box.ly=80", &out) == 0);
  double total;
  const auto rows = phaseRows(out, total);
  INFO(out);
  checkTableAddsUp(rows, total);
  CHECK(phaseMs(rows, "colloid near-solvent forces") > 0.0);
  CHECK(phaseMs(rows, "colloid pair + wall forces") > 0.0);
  CHECK(phaseMs(rows, "colloid bookkeeping") > 0.0);
}

TEST_CASE("bench memory measures the triad at 1 and 2 threads", "[bench]") {
  std::string out;
  REQUIRE(clogsim::test::runClogsim("bench memory --mb 16 --repeat 2", &out) == 0);
  INFO(out);
  const std::regex row(R"(\((memory|in cache)\)\s+([12])\s+([0-9.]+))");
  int rows = 0;
  for (auto it = std::sregex_iterator(out.begin(), out.end(), row); it != std::sregex_iterator(); ++it) {
    ++rows;
    CHECK(std::stod((*it)[3]) > 0.5);  // GB/s: any machine this runs on does better
  }
  CHECK(rows == 4);
  std::string err;
  CHECK(clogsim::test::runClogsim("bench memory --mb 0", nullptr, &err) != 0);
  CHECK(err.find("--mb") != std::string::npos);
}
