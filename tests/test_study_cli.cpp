// `clogsim units` and `clogsim compare` from the command line: the printed
// table, the machine-readable forms, and one clear line for bad input.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "core/CsvTable.h"
#include "study/PhysicalUnits.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

void expectOneLineError(const std::string& args, const std::string& expect) {
  std::string out, err;
  const int rc = test::runClogsim(args, &out, &err);
  INFO("args: " << args << "\nstderr: " << err);
  CHECK(rc != 0);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.find("clogsim: error:") == 0);
  CHECK(err.find(expect) != std::string::npos);
}

// A run folder whose k/k0 decays with time constant tauHours (time_h and k_over_k0 columns).
void writeRun(const fs::path& d, double eps, double tauHours) {
  fs::create_directories(d);
  test::writeText(d / "config.toml", "[colloids]\neps_cc = " + std::to_string(eps) + "\n");
  std::ostringstream ts;
  ts << "step,time,time_h,mean_vy,k_over_k0\n";
  for (int i = 0; i <= 60; ++i)
    ts << i << "," << i << "," << 0.1 * i << ",0.01," << std::exp(-0.1 * i / tauHours) << "\n";
  test::writeText(d / "timeseries.csv", ts.str());
}

}  // namespace

TEST_CASE("clogsim units prints the docs/MODEL.md section 2 table", "[cli][units]") {
  std::string out, err;
  REQUIRE(test::runClogsim("units", &out, &err) == 0);
  INFO(out);
  for (const char* s :
       {"200 1/s", "30 s", "0.00333 m/s", "7.28e-14 m^2/s", "1.37e+05", "0.01", "124 s", "2.5 uL"})
    CHECK(out.find(s) != std::string::npos);
  CHECK(out.find("seconds per t0") == std::string::npos);  // only with --diffusion

  REQUIRE(test::runClogsim("units --flow-rate 10", &out) == 0);
  CHECK(out.find("400 1/s") != std::string::npos);
  CHECK(out.find("15 s") != std::string::npos);

  // The time mapping: D_sim = 0.0025 a0^2/t0, R_sim = 1.5 -> tau_D_sim = 900 t0.
  REQUIRE(test::runClogsim("units --diffusion 0.0025", &out) == 0);
  CHECK(out.find("900 t0") != std::string::npos);
  CHECK(out.find("0.137 s/t0") != std::string::npos);  // 123.7 s / 900
  CHECK(out.find("0.00137 s") != std::string::npos);   // per MD step of 0.01 t0
  CHECK(out.find("3.82 h") != std::string::npos);      // 1e7 steps

  REQUIRE(test::runClogsim("units --diffusion 0.0025 --csv", &out) == 0);
  CHECK(out.find("seconds_per_time,seconds per t0,0.137") != std::string::npos);
  REQUIRE(test::runClogsim("units --json --steps 2e6 --dt-md 0.02 --diffusion 0.01 --radius-sim 2", &out) ==
          0);
  CHECK(out.find("\"key\": \"run_duration\"") != std::string::npos);
  CHECK(out.find("\"rows\"") != std::string::npos);

  const std::string dir = test::tempDir("units-cli");
  REQUIRE(test::runClogsim("units --measured --diffusion 0.0025 --write-units " + dir + "/units.toml",
                           &out) == 0);
  const study::TimeMapping m = study::TimeMapping::readFile(dir + "/units.toml");
  CHECK(m.tauDSim == Approx(900.0));
  CHECK(m.source == "measured VACF");
  CHECK(m.secondsPerTime == Approx(m.tauDSeconds / 900.0));
}

TEST_CASE("clogsim units refuses bad numbers with one line", "[cli][units]") {
  expectOneLineError("units --flow-rate -5", "--flow-rate (uL/min) must be > 0");
  expectOneLineError("units --flow-rate abc", "--flow-rate (uL/min) must be a number, got 'abc'");
  expectOneLineError("units --depth 0", "--depth (um) must be > 0");
  expectOneLineError("units --viscosity 1e-3x", "must be a number");
  expectOneLineError("units --temperature nan", "must be a number");
  expectOneLineError("units --diffusion 0", "--diffusion (a0^2/t0) must be > 0");
  expectOneLineError("units --diffusion 0.01 --radius-sim -1", "--radius-sim (a0) must be > 0");
  expectOneLineError("units --steps none", "--steps (MD steps) must be a number");
  expectOneLineError("units --write-units /tmp/x.toml", "--write-units needs --diffusion");
  std::string out;
  CHECK(test::runClogsim("units --help", &out) == 0);
  CHECK(out.find("uL/min") != std::string::npos);
  CHECK(out.find("kg/m^3") != std::string::npos);
}

TEST_CASE("clogsim compare ranks run folders against a log and writes the table", "[cli][matching]") {
  const fs::path dir = test::tempDir("compare-cli");
  writeRun(dir / "slow", 2.0, 20.0);
  writeRun(dir / "mid", 10.0, 4.0);
  writeRun(dir / "fast", 50.0, 1.0);
  std::ostringstream log;
  log << "# units: time=min, dp=kPa, q=uL/min\ntime,dp,q\n";
  for (int i = 0; i <= 30; ++i) log << 10 * i << "," << 3.0 * std::exp(10.0 * i / 60.0 / 4.0) << ",10\n";
  test::writeText(dir / "lab.csv", log.str());
  std::string out, err;
  const std::string runs =
      (dir / "slow").string() + " " + (dir / "mid").string() + " " + (dir / "fast").string();
  REQUIRE(test::runClogsim("compare --log " + (dir / "lab.csv").string() + " " + runs + " -o " +
                               (dir / "ranking.csv").string(),
                           &out, &err) == 0);
  INFO(out << err);
  CHECK(out.find("best eps_cc = 10 kT: distance") != std::string::npos);
  CHECK(out.find("next smaller eps_cc: 2 kT") != std::string::npos);
  CHECK(out.find("next larger eps_cc:  50 kT") != std::string::npos);
  std::ifstream f(dir / "ranking.csv");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  CHECK(text.find("rank,run,eps_cc,distance,overlap_h,samples,time_source,k_source\n1,mid,10,") !=
        std::string::npos);

  // The log as k/k0 over hours, for a plot overlay: dp rises e-fold in 4 h at constant Q.
  REQUIRE(test::runClogsim("compare --log " + (dir / "lab.csv").string() + " " + runs + " --log-csv " +
                           (dir / "lab_k.csv").string()) == 0);
  const CsvTable lk = CsvTable::read((dir / "lab_k.csv").string());
  REQUIRE(lk.rows() == 31);
  CHECK(lk.column("time_h")[30] == Approx(5.0));
  CHECK(lk.column("k_over_k0")[0] == Approx(1.0));
  CHECK(lk.column("k_over_k0")[30] == Approx(std::exp(-5.0 / 4.0)).epsilon(1e-5));

  // No overlap: reported, non-zero exit.
  CHECK(test::runClogsim("compare --min-overlap 100 --log " + (dir / "lab.csv").string() + " " + runs, &out,
                         &err) == 4);
  CHECK(out.find("nothing to rank") != std::string::npos);
  CHECK(err.find("no run overlaps") != std::string::npos);

  // Bad input: one line.
  test::writeText(dir / "bad.csv", "time_h,dp_psi,q_ul_min\n0,1,10\n1,1,0\n");
  expectOneLineError("compare --log " + (dir / "bad.csv").string() + " " + runs,
                     "line 3: flow rate 0 must be > 0");
  expectOneLineError("compare --log " + (dir / "missing.csv").string() + " " + runs, "no such file");
  expectOneLineError("compare --log " + (dir / "lab.csv").string() + " " + (dir / "nowhere").string(),
                     "does not exist");
  expectOneLineError("compare --baseline-samples 1.5 --log " + (dir / "lab.csv").string() + " " + runs,
                     "--baseline-samples must be a whole number");
  expectOneLineError("compare --seconds-per-time -1 --log " + (dir / "lab.csv").string() + " " + runs,
                     "--seconds-per-time (s/t0) must be > 0");
  CHECK(test::runClogsim("compare --help", &out) == 0);
  CHECK(out.find("--baseline-samples") != std::string::npos);
}
