// The study driver, Darcy curves and calibration commands.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "core/CsvTable.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

// Two clean small channels: 'a' short, 'b' long enough to be stopped.
std::string twoRunStudy(const std::string& dir, std::int64_t bSteps) {
  test::writeText(fs::path(dir) / "base.toml",
        "[box]\nlx = 20\nly = 40\n[solvent]\nbody_force = 2e-4\n[run]\nsteps = 400\nprogress = \"never\"\n"
        "[output]\ninterval = 100\nvtk_interval = 0\ncheckpoint_interval = 2000\n");
  const fs::path study = fs::path(dir) / "two.toml";
  test::writeText(study, "[study]\nname = \"two\"\nconfig = [\"base.toml\"]\nset = [\"run.seed=3\"]\n"
               "[[run]]\nname = \"a\"\n"
               "[[run]]\nname = \"b\"\nset = [\"run.steps=" + std::to_string(bSteps) + "\"]\n");
  return study.string();
}

}  // namespace

TEST_CASE("A study runs every run once, and a second call skips the finished ones", "[study]") {
  const std::string dir = test::tempDir("study-basic");
  const std::string study = twoRunStudy(dir, 600);
  std::string out, err;
  REQUIRE(test::runClogsim("study " + study + " -o " + dir + "/out", &out, &err) == 0);
  CHECK(fs::exists(fs::path(dir) / "out/a/summary.txt"));
  CHECK(fs::exists(fs::path(dir) / "out/b/summary.txt"));
  CHECK(CsvTable::read(dir + "/out/b/timeseries.csv").column("step").back() == 600);
  CHECK_THAT(err, Catch::Contains("run 2/2 'b' (starting)"));
  REQUIRE(test::runClogsim("study " + study + " -o " + dir + "/out", &out, &err) == 0);
  CHECK_THAT(err, Catch::Contains("'a' finished earlier: skipped") && Catch::Contains("'b' finished earlier: skipped"));
  REQUIRE(test::runClogsim("study " + study + " -o " + dir + "/out --dry-run", &out, &err) == 0);
  CHECK_THAT(out, Catch::Contains("finished"));
}

TEST_CASE("A study stopped during a run continues it from its checkpoint and skips the finished run", "[study]") {
  const std::string dir = test::tempDir("study-stop");
  const std::string study = twoRunStudy(dir, 60000);
  const std::string outDir = dir + "/out";
  // Stop the driver with SIGTERM as soon as run 'b' has written its first checkpoint.
  const std::string cmd = "sh -c '" + std::string(CLOGSIM_BINARY) + " study " + study + " -o " + outDir + " 2>" +
                          dir + "/err1 & pid=$!; i=0; until ls " + outDir +
                          "/b/checkpoints/*.h5 >/dev/null 2>&1 || [ $i -gt 600 ]; do sleep 0.05; i=$((i+1)); done; "
                          "kill -TERM $pid; wait $pid; echo $? >" + dir + "/rc'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(test::readText(fs::path(dir) / "rc") == "143\n");
  CHECK_THAT(test::readText(fs::path(dir) / "err1"), Catch::Contains("stopped by signal 15 during run 'b'"));
  CHECK(fs::exists(fs::path(outDir) / "a/summary.txt"));
  REQUIRE_FALSE(fs::exists(fs::path(outDir) / "b/summary.txt"));
  std::string out, err;
  REQUIRE(test::runClogsim("study " + study + " -o " + outDir, &out, &err) == 0);
  CHECK_THAT(err, Catch::Contains("'a' finished earlier: skipped") &&
                      Catch::Contains("'b' (continuing from its checkpoint)"));
  CHECK(CsvTable::read(outDir + "/b/timeseries.csv").column("step").back() == 60000);
}

TEST_CASE("Study files with mistakes are refused before any run starts", "[study]") {
  const std::string dir = test::tempDir("study-bad");
  test::writeText(fs::path(dir) / "nobase.toml", "[study]\nconfig = [\"missing.toml\"]\n[[run]]\nname = \"x\"\n");
  test::writeText(fs::path(dir) / "noruns.toml", "[study]\nname = \"n\"\n");
  test::writeText(fs::path(dir) / "twice.toml", "[study]\n[[run]]\nname = \"x\"\n[[run]]\nname = \"x\"\n");
  test::writeText(fs::path(dir) / "badset.toml",
        "[study]\n[[run]]\nname = \"ok\"\n[[run]]\nname = \"y\"\nset = [\"solvent.alpha_deg=200\"]\n");
  test::writeText(fs::path(dir) / "twodrive.toml",
        "[study]\nset = [\"solvent.body_force=1e-4\"]\n[[run]]\nname = \"y\"\nset = [\"flow.mean_velocity=0.1\"]\n");
  const std::pair<const char*, const char*> cases[] = {
      {"nobase.toml", "missing.toml' does not exist"},
      {"noruns.toml", "has no [[run]] entries"},
      {"twice.toml", "the name 'x' is used twice"},
      {"badset.toml", "run 'y': 'solvent.alpha_deg' = 200 is out of range"},
      {"twodrive.toml", "2 drivings at once"},
      {"absent.toml", "does not exist"},
  };
  for (const auto& [file, message] : cases) {
    std::string err;
    INFO(file);
    CHECK(test::runClogsim("study " + dir + "/" + file + " -o " + dir + "/out", nullptr, &err) == 2);
    CHECK_THAT(err, Catch::Contains(message));
    CHECK_FALSE(fs::exists(fs::path(dir) / "out"));
  }
}

TEST_CASE("Darcy of clean channels: slope 1 of flux against gradient, and bad input", "[study]") {
  const std::string dir = test::tempDir("darcy");
  // Three gradients of a narrow clean channel started on the Poiseuille profile: mean velocity
  // 0.05 to 0.2 against a thermal noise of the mean of 0.005, correlated over tau = 60 t0.
  int seed = 5;  // independent noise per run
  for (const char* g : {"1e-3", "2e-3", "4e-3"}) {
    const std::string args = "run --set box.lx=20 --set box.ly=400 --set solvent.body_force=" + std::string(g) +
                             " --set flow.initial_profile=poiseuille --set run.steps=10000 --set run.warmup=1000"
                             " --set output.vtk_interval=0 --set run.seed=" + std::to_string(seed++) + " --output " + dir + "/g" + g;
    REQUIRE(test::runClogsim(args) == 0);
  }
  std::string out, err;
  REQUIRE(test::runClogsim("darcy " + dir + "/g1e-3 " + dir + "/g2e-3 " + dir + "/g4e-3 -o " + dir + "/d.csv", &out,
                           &err) == 0);
  INFO(out << err);
  double slope = 0, e = 0;
  REQUIRE(std::sscanf(out.substr(out.find("log-log slope: ")).c_str(), "log-log slope: %lf +- %lf", &slope, &e) == 2);
  CHECK(slope == Approx(1.0).margin(3.0 * e));
  CHECK(e < 0.1);
  CHECK(CsvTable::read(dir + "/d.csv").rows() == 3);
  CHECK(test::runClogsim("darcy " + dir + "/g1e-3", nullptr, &err) == 2);
  CHECK_THAT(err, Catch::Contains("at least two run folders"));
  CHECK(test::runClogsim("darcy " + dir + "/g1e-3 " + dir + "/nothing", nullptr, &err) == 3);
  CHECK_THAT(err, Catch::Contains("not a run folder"));
}
