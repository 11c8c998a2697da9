// The command line: bad input gives one clear line naming the problem, a
// non-zero exit and no output; a good run leaves a complete run folder.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "TestSupport.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

// Runs `clogsim run` with `args` into a fresh folder; checks it fails cleanly
// with a message containing `expect`, and that the folder was not created.
void expectRejected(const std::string& args, const std::string& expect) {
  const std::string dir = test::tempDir("rejected");
  const fs::path out = fs::path(dir) / "run";
  std::string err;
  const int rc = test::runClogsim("run -q -o " + out.string() + " " + args, nullptr, &err);
  INFO("args: " << args << "\nstderr: " << err);
  CHECK(rc != 0);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.find("clogsim: error:") == 0);
  CHECK(err.find(expect) != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

}  // namespace

TEST_CASE("bad input is rejected with one clear line and nothing written", "[cli]") {
  const std::string dir = test::tempDir("cli-configs");
  const fs::path bad = fs::path(dir) / "bad.toml";
  test::writeText(bad, "[solvent]\nalpah_deg = 90\n");
  expectRejected("--config " + bad.string(), "unknown config key 'solvent.alpah_deg'");
  expectRejected("--config " + (fs::path(dir) / "missing.toml").string(), "does not exist");
  const fs::path text = fs::path(dir) / "text.toml";
  test::writeText(text, "[solvent]\ndensity = \"five\"\n");
  expectRejected("--config " + text.string(), "'solvent.density' must be a number");
  const fs::path broken = fs::path(dir) / "broken.toml";
  test::writeText(broken, "[solvent\ndensity = 5\n");
  expectRejected("--config " + broken.string(), "line 1");
  expectRejected("--set solvent.density=abc", "must be a number");
  expectRejected("--set solvent.density=0", "solvent.density");
  expectRejected("--set solvent.density=-2", "'solvent.density' = -2 is out of range: it must lie in (0,");
  expectRejected("--set solvent.alpha_deg=180", "(0, 180)");
  expectRejected("--set solvent.alpha_deg=0", "(0, 180)");
  expectRejected("--set box.lx=1", "'box.lx' = 1 is out of range: it must lie in [2,");
  expectRejected("--set box.ly=1", "'box.ly' = 1 is out of range: it must lie in [2,");
  expectRejected("--set solvent.dt=0", "'solvent.dt' = 0 is out of range: it must lie in (0,");
  expectRejected("--set solvent.dt=-0.1", "'solvent.dt' = -0.1 is out of range");
  expectRejected("--set box.x_boundary=open", "must be one of walls, periodic");
  expectRejected("--set run.steps=1.5", "whole number");
  expectRejected("--set nokey", "section.key=value");
}

TEST_CASE("a mistyped command is named, with the list of commands", "[cli]") {
  std::string err;
  CHECK(test::runClogsim("rnu --set box.lx=20", nullptr, &err) == 2);
  INFO(err);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.rfind("clogsim: error: unknown command 'rnu'; the commands are: run, ", 0) == 0);
  CHECK(test::runClogsim("", nullptr, &err) == 2);
  CHECK(err.find("A subcommand is required") != std::string::npos);
}

TEST_CASE("an unwritable output directory is an error that writes nothing", "[cli]") {
  const std::string dir = test::tempDir("cli-unwritable");
  const fs::path file = fs::path(dir) / "a-file";
  test::writeText(file, "x");
  std::string err;
  const int rc = test::runClogsim("run -q --set run.steps=10 -o " + (file / "run").string(), nullptr, &err);
  CHECK(rc != 0);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.find("cannot create output directory") != std::string::npos);
  const int rc2 = test::runClogsim("run -q --set run.steps=10 -o /proc/clogsim-run", nullptr, &err);
  CHECK(rc2 != 0);
  CHECK(test::lineCount(err) == 1);
}

TEST_CASE("a run leaves a complete folder and refuses to overwrite it by accident", "[cli]") {
  const std::string dir = test::tempDir("cli-run");
  const fs::path out = fs::path(dir) / "run";
  const std::string args = "run -q -o " + out.string() +
                           " --set box.lx=10 --set box.ly=12 --set run.steps=50 --set solvent.body_force=0.001"
                           " --set output.interval=10";
  std::string err;
  REQUIRE(test::runClogsim(args, nullptr, &err) == 0);
  for (const char* f : {"config.toml", "timeseries.csv", "profile.csv", "summary.txt"})
    CHECK(fs::exists(out / f));
  std::ifstream ts(out / "timeseries.csv");
  std::string line;
  int rows = 0, comments = 0;
  while (std::getline(ts, line)) (line.rfind('#', 0) == 0 ? comments : rows)++;
  CHECK(comments >= 2);  // provenance and units
  CHECK(rows == 1 + 6);  // header + steps 0, 10, ..., 50
  // The resolved config reads back as a config.
  CHECK(test::runClogsim("run -q --config " + (out / "config.toml").string() + " --set run.steps=1 -o " +
                         (fs::path(dir) / "again").string()) == 0);
  // A second run into the same folder needs --overwrite.
  CHECK(test::runClogsim(args, nullptr, &err) != 0);
  CHECK(err.find("--overwrite") != std::string::npos);
  CHECK(test::runClogsim(args + " --overwrite") == 0);
}

TEST_CASE("the version names the revision and every subcommand has --help", "[cli]") {
  std::string out;
  CHECK(test::runClogsim("--version", &out) == 0);
  CHECK(out.find("revision") != std::string::npos);
  for (const char* sub : {"run", "bench", "bench srd", "keys"}) {
    INFO(sub);
    CHECK(test::runClogsim(std::string(sub) + " --help", &out) == 0);
    CHECK(out.find("Usage") != std::string::npos);
  }
  CHECK(test::runClogsim("nosuchcommand") != 0);
}
