// The input checks of the hardening: integers that do not wrap, messages that
// name the key and its range, TOML types, cross-key checks (cut-off, solvent
// exclusion, packing), the memory estimate, config paths that are not files,
// bounded set-up loops that SIGTERM ends, and `clogsim run --check`.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <fstream>

#include "TestSupport.h"
#include "colloids/ColloidInsertion.h"
#include "core/Errors.h"
#include "core/StopSignal.h"
#include "core/SystemMemory.h"
#include "io/ConfigKeys.h"
#include "sim/MemoryEstimate.h"
#include "sim/Simulation.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

// The message of the ConfigError that applying `sets` and validating throws ("" if none).
std::string refusal(const std::vector<std::string>& sets) {
  Config c;
  try {
    for (const std::string& s : sets) applySetting(c, s);
    validate(c);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("integers are refused, not wrapped, with the key and its range", "[config][wrap]") {
  Config c;
  CHECK_THROWS_WITH(applySetting(c, "box.lx=4294967316"),
                    "'box.lx' = 4294967316 is out of range: it must lie in [2, 100000]");
  CHECK(c.box.lx == 75);  // untouched, not 20
  CHECK_THROWS_WITH(applySetting(c, "run.seed=18446744073709551617"), Catch::Contains("'run.seed' = 18446744073709551617"));
  CHECK_THROWS_WITH(applySetting(c, "colloids.count=-1"), Catch::Contains("'colloids.count' = -1 is out of range"));
  CHECK_THROWS_WITH(applySetting(c, "box.lx=1.5"), "'box.lx' must be a whole number in [2, 100000], got '1.5'");
  CHECK_THROWS_WITH(applySetting(c, "run.steps=2.5"), "'run.steps' must be a whole number >= 0, got '2.5'");
  CHECK_THROWS_WITH(applySetting(c, "solvent.kT=1e400"), Catch::Contains("'solvent.kT' = 1e400 is out of range"));
  for (const char* bad : {"nan", "inf", "-inf", "", " 5", "5 ", "0x10", "1_000"}) {
    INFO(bad);
    CHECK_THROWS_WITH(applySetting(c, std::string("solvent.density=") + bad),
                      Catch::Contains("'solvent.density' must be a number in (0, 1000]"));
  }
  CHECK_THROWS_WITH(applySetting(c, "box.lx=-0e0"), Catch::Contains("'box.lx' = -0e0 is out of range"));
  applySetting(c, "run.warmup=-0");
  CHECK(c.run.warmup == 0);
  applySetting(c, "run.steps=1e6");
  CHECK(c.run.steps == 1000000);
}

TEST_CASE("TOML values must have the type of their key", "[config]") {
  Config c;
  CHECK_THROWS_WITH(loadConfigText(c, "[solvent]\ndensity = \"5\"\n", "t"),
                    Catch::Contains("'solvent.density' must be a number, not a string"));
  CHECK_THROWS_WITH(loadConfigText(c, "[box]\nx_boundary = 1\n", "t"), Catch::Contains("a quoted string"));
  CHECK_THROWS_WITH(loadConfigText(c, "[run]\nstop_when_settled = 1\n", "t"), Catch::Contains("true or false"));
  CHECK_THROWS_WITH(loadConfigText(c, "[box]\nlx = 4294967316\n", "t"), Catch::Contains("'box.lx' = 4294967316"));
  CHECK_THROWS_WITH(loadConfigText(c, "[box]\nlx = nan\n", "t"), Catch::Contains("'box.lx' must be a whole number"));
  CHECK_THROWS_WITH(loadConfigText(c, "[box.deep.deeper]\nlx = 3\n", "t"), Catch::Contains("unknown config key 'box.deep'"));
  CHECK_THROWS_WITH(loadConfigText(c, "[box]\nlx = [1, 2]\n", "t"), Catch::Contains("not a table or array"));
  loadConfigText(c, "[box]\nlx = 12\n[run]\nsteps = 1e3\n", "t");
  CHECK(c.box.lx == 12);
  CHECK(c.run.steps == 1000);
}

TEST_CASE("run.warmup must be below run.steps", "[config]") {
  CHECK(has(refusal({"run.steps=100", "run.warmup=200"}), "run.warmup = 200 must be below run.steps = 100"));
  CHECK(has(refusal({"run.steps=100", "run.warmup=100"}), "run.warmup"));
  CHECK(refusal({"run.steps=100", "run.warmup=99"}).empty());
}

TEST_CASE("colloid keys are checked while colloids are off", "[config][colloids]") {
  CHECK(has(refusal({"colloids.sigma_cs=1000"}), "'colloids.sigma_cs' = 1000 is out of range: it must lie in (0, 100]"));
  CHECK(has(refusal({"colloids.diameter=1e-9"}), "'colloids.diameter' = 1e-9 is out of range"));
  CHECK(has(refusal({"colloids.eps_cs=-1"}), "'colloids.eps_cs' = -1"));
  CHECK(has(refusal({"colloids.mass=1e-300"}), "colloids.mass = 1e-300 must be 0 (the displaced fluid) or at least"));
  CHECK(has(refusal({"colloids.k_attractive=20"}), "colloids.k_repulsive"));
}

TEST_CASE("the cut-off and the solvent exclusion must fit the box", "[config][colloids]") {
  // A periodic box of 12: a cut-off of 6 would meet the disc's own image.
  CHECK(has(refusal({"box.ly=12", "colloids.count=2", "colloids.cutoff=6"}),
            "colloids.cutoff = 6 must be below half the periodic box (box.ly / 2 = 6 a0)"));
  CHECK(refusal({"box.ly=12", "colloids.count=2", "colloids.cutoff=5.9"}).empty());
  // sigma_cs = 100 keeps the solvent out of about the whole default box: refused before the relocation.
  CHECK(has(refusal({"colloids.count=1", "colloids.sigma_cs=100"}), "colloids.sigma_cs = 100: the 1 disc would"));
  CHECK(has(refusal({"colloids.count=1", "colloids.sigma_cs=100"}), "lower colloids.sigma_cs"));
  CHECK(has(refusal({"box.x_boundary=periodic", "colloids.count=1", "colloids.sigma_cs=40"}),
            "not below half the periodic box (min(box.lx, box.ly) / 2 = 37.5 a0)"));
  CHECK(has(refusal({"colloids.count=40", "colloids.sigma_cs=12"}), "would keep the solvent out of"));
  CHECK(refusal({"colloids.count=40", "colloids.sigma_cs=1.3"}).empty());
}

TEST_CASE("too many discs are refused before insertion, and insertion is quick", "[config][colloids]") {
  // A million half-cell discs in the default box: refused by the packing bound, at once.
  CHECK(has(refusal({"colloids.count=1000000", "colloids.diameter=0.5", "colloids.insert_gap=0"}),
            "is too high to insert at random without overlap"));
  // 100000 discs that do fit: inserted in well under a second (a neighbour grid; a scan of every disc per
  // candidate took about 10 s), and 3000 of them checked against each other for overlap.
  Config c;
  for (const char* s : {"box.lx=1000", "box.ly=1000", "colloids.count=100000", "colloids.diameter=1",
                        "colloids.insert_gap=0.2", "colloids.sigma_cs=0.4"})
    applySetting(c, s);
  validate(c);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(insertColloids(c.box, c.solvent, c.colloids, 7).size() == 100000);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 3.0);
  for (const char* s : {"box.lx=150", "box.ly=150", "colloids.count=3000", "box.x_boundary=periodic"})
    applySetting(c, s);
  validate(c);
  const Colloids col = insertColloids(c.box, c.solvent, c.colloids, 7);
  REQUIRE(col.size() == 3000);
  std::size_t close = 0;
  for (std::size_t i = 0; i < col.size(); ++i)
    for (std::size_t j = i + 1; j < col.size(); ++j) {
      const double dx = Box::minimumImage(col.x[i] - col.x[j], c.box.lx);
      const double dy = Box::minimumImage(col.y[i] - col.y[j], c.box.ly);
      close += dx * dx + dy * dy < 1.2 * 1.2 * (1 - 1e-12);
    }
  CHECK(close == 0);
}

TEST_CASE("the solvent relocation gives up with a ConfigError instead of spinning", "[config][colloids]") {
  Config c = test::smallConfig(10, 10, XBoundary::Periodic);
  Colloids col;
  col.add(5.0, 5.0, 1.0, 1.0);
  SolventParticles p;
  p.resize(10);
  for (std::size_t i = 0; i < p.size(); ++i) p.x[i] = p.y[i] = 5.0;
  // A reach of 8 covers the whole 10 x 10 periodic box: there is nowhere to go.
  CHECK_THROWS_AS(relocateSolvent(c.box, 1, col, 8.0, p), ConfigError);
  CHECK_THROWS_WITH(relocateSolvent(c.box, 1, col, 8.0, p), Catch::Contains("lower colloids.sigma_cs"));
}

TEST_CASE("SIGTERM ends the set-up loops with Interrupted", "[config][signal]") {
  Config c = test::smallConfig(20, 30, XBoundary::Walls);
  applySetting(c, "colloids.count=10");
  validate(c);
  StopSignal::install();
  std::raise(SIGTERM);
  CHECK_THROWS_AS(Simulation(c), Interrupted);
  Colloids col;
  col.add(5.0, 5.0, 1.0, 1.5);
  SolventParticles p;
  p.resize(1);
  CHECK_THROWS_AS(relocateSolvent(c.box, 1, col, 1.3, p), Interrupted);
  StopSignal::clear();
  CHECK_NOTHROW(Simulation(c));
}

namespace {

// `clogsim <args>` sent SIGTERM after two seconds (SIGKILL if it still runs 20 s
// later); its exit status and stderr.
struct Stopped {
  std::string rc, err;
};
Stopped stopAfterTwoSeconds(const std::string& dir, const std::string& args) {
  const std::string cmd = std::string(CLOGSIM_BINARY) + " " + args + " >/dev/null 2>" + dir +
                          "/err & pid=$!; sleep 2; kill -TERM $pid; i=0; "
                          "while kill -0 $pid 2>/dev/null && [ $i -lt 200 ]; do sleep 0.1; i=$((i+1)); done; "
                          "kill -KILL $pid 2>/dev/null; wait $pid; echo $? >" + dir + "/rc";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return {test::readText(dir + "/rc"), test::readText(dir + "/err")};
}

}  // namespace

TEST_CASE("SIGTERM during the clean reference run of k0 ends the run at once, with nothing to continue",
          "[config][signal]") {
  const std::string dir = test::tempDir("sigterm-k0");
  const Stopped s = stopAfterTwoSeconds(dir, "run -q --set box.lx=20 --set box.ly=30 --set solvent.body_force=0.001 "
                                             "--set flow.k0=reference --set flow.k0_steps=100000000 -o " + dir + "/run");
  INFO("stderr: " << s.err);
  CHECK(s.rc == "143\n");  // 137: still running 20 s after the signal
  CHECK(test::lineCount(s.err) == 1);
  CHECK(s.err.find("clogsim: stopped by SIGTERM during the clean reference run of k0") == 0);
  // The same folder takes a new run without --overwrite.
  CHECK(test::runClogsim("run -q --set box.lx=20 --set box.ly=30 --set run.steps=20 -o " + dir + "/run") == 0);
}

TEST_CASE("SIGTERM stops the commands without a checkpoint too: bench, measure vacf", "[config][signal]") {
  const std::string dir = test::tempDir("sigterm-commands");
  for (const char* args : {"bench srd --steps 100000000", "measure vacf --set box.lx=20 --set box.ly=20 --steps 100000000"}) {
    const Stopped s = stopAfterTwoSeconds(dir, args);
    INFO(args << "\nstderr: " << s.err);
    CHECK(s.rc == "143\n");
    CHECK(s.err.find("clogsim: stopped by SIGTERM during ") != std::string::npos);
  }
}

TEST_CASE("the memory estimate is checked against what is available", "[config][memory]") {
  Config c;
  c.box.lx = 10000;
  c.box.ly = 10000;
  c.solvent.density = 10;  // 1e9 particles: 44 GB, and 1e8 cells: 10 GB
  c.output.vtkInterval = 0;
  const double need = estimateMemory(c).total();
  CHECK(need > 5.0e10);
  CHECK(need < 6.0e10);
  c.output.vtkInterval = 1000;  // the averaged fields: 20 GB more
  CHECK(estimateMemory(c).total() > need + 1.5e10);
  c.output.vtkInterval = 0;
  CHECK_THROWS_WITH(validateMemory(c, 23'000'000'000ull),
                    Catch::StartsWith("this box needs " + formatBytes(need) + ", 23 GB are available"));
  CHECK_NOTHROW(validateMemory(c, 100'000'000'000ull));
  CHECK_NOTHROW(validateMemory(Config{}, 1'000'000'000ull));  // the default box: about 10 MB
  CHECK(estimateMemory(Config{}).total() < 2e7);
  CHECK(parseMemAvailable("MemTotal:       32000000 kB\nMemAvailable:   23000000 kB\n") == 23'552'000'000ull);
  CHECK(parseMemAvailable("nothing here\n") == 0);
  CHECK(formatBytes(4.8e10) == "48 GB");
  CHECK(formatBytes(3.5e9) == "3.5 GB");
}

TEST_CASE("a folder or an unreadable file as the config is refused", "[config][cli]") {
  const std::string dir = test::tempDir("config-paths");
  Config c;
  CHECK_THROWS_WITH(loadConfigFile(c, dir), Catch::Contains("is a folder, not a TOML file"));
  const fs::path out = fs::path(dir) / "run";
  std::string err;
  CHECK(test::runClogsim("run -q --check -c " + dir + " -o " + out.string(), nullptr, &err) == 2);
  CHECK(err.find("clogsim: error: config file '" + dir + "' is a folder") == 0);
  CHECK(test::lineCount(err) == 1);
  CHECK_FALSE(fs::exists(out));
  const fs::path locked = fs::path(dir) / "locked.toml";
  test::writeText(locked, "[box]\nlx = 10\n");
  fs::permissions(locked, fs::perms::none);
  if (::geteuid() != 0) CHECK_THROWS_WITH(loadConfigFile(c, locked.string()), Catch::Contains("cannot be read"));
}

TEST_CASE("clogsim run --check validates and writes nothing", "[config][cli]") {
  const std::string dir = test::tempDir("run-check");
  const fs::path out = fs::path(dir) / "run";
  std::string stdoutText, err;
  CHECK(test::runClogsim("run --check -o " + out.string() + " --set box.lx=10 --set box.ly=12", &stdoutText, &err) == 0);
  CHECK(has(stdoutText, "config ok: 600 solvent particles"));
  CHECK(err.empty());
  CHECK(test::runClogsim("run --check -o " + out.string() + " --set box.lx=4294967316", nullptr, &err) == 2);
  CHECK(err == "clogsim: error: 'box.lx' = 4294967316 is out of range: it must lie in [2, 100000]\n");
  CHECK(test::runClogsim("run --check -o " + out.string() + " --set run.steps=10 --set run.warmup=20", nullptr,
                         &err) == 2);
  CHECK(has(err, "run.warmup = 20 must be below run.steps = 10"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("the 3-D slot's bad input: one line, exit 2, nothing written", "[config][srd3d]") {
  CHECK(has(refusal({"box.lz=1"}), "box.lz = 1: a 3-D slot needs at least 3 cells"));
  CHECK(has(refusal({"box.lz=2"}), "box.lz = 2: a 3-D slot needs at least 3 cells"));
  CHECK(refusal({"box.lz=3"}).empty());
  CHECK(has(refusal({"box.z_boundary=\"periodic\""}), "box.z_boundary is a 3-D key and this is a 2-D run"));
  CHECK(has(refusal({"box.lz=4", "colloids.count=2", "colloids.diameter=5"}),
            "colloids.diameter = 5 is larger than the depth box.lz = 4"));
  CHECK(refusal({"box.lz=12", "colloids.count=2"}).empty());
  CHECK(has(refusal({"box.lz=12", "colloids.area_fraction=0.1"}), "colloids.area_fraction is a 2-D key"));
  CHECK(has(refusal({"box.lz=12", "colloids.count=2", "colloids.wall=\"sticky_sliding\""}),
            "colloids.wall = sticky_sliding is not built for the 3-D slot yet"));
  CHECK(has(refusal({"box.lz=6", "box.lx=8", "box.ly=12", "colloids.count=40"}),
            "colloids.count = 40 is too high to insert at random"));
  CHECK(has(refusal({"box.lz=6", "box.lx=4", "colloids.count=2"}), "does not fit in the slot's cross-section"));
  // Memory and particle count follow the volume, not the area.
  Config c;
  applySetting(c, "box.lz=10");
  CHECK(solventParticleCount(c) == static_cast<std::size_t>(5 * 75 * 450 * 10));
  CHECK(estimateMemory(c).solvent > 10.0 * 5 * 75 * 450 * 52);
  // What does not run 3-D yet says so and writes nothing.
  const fs::path out = fs::temp_directory_path() / ("clogsim-3d-run-" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string err;
  CHECK(test::runClogsim("measure k0 --set box.lz=8 --set box.lx=10 --set box.ly=12 --set flow.mean_velocity=0.1",
                         nullptr, &err) == 2);
  CHECK(has(err, "the 3-D slot runs in clogsim run and clogsim bench srd only so far"));
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  for (const char* bad : {" --set flow.peclet=5",
                          " --set box.x_boundary=\"periodic\" --set box.z_boundary=\"periodic\" --set flow.mean_velocity=0.1",
                          " --set output.frame_interval=100", " --set colloids.count=2 --set colloids.diameter=9"}) {
    CHECK(test::runClogsim("run -q --set box.lz=8 --set box.lx=10 --set box.ly=12 -o " + out.string() + bad, nullptr,
                           &err) == 2);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
  CHECK(test::runClogsim("bench srd --set box.lz=2 --steps 1", nullptr, &err) == 2);
  CHECK(has(err, "box.lz = 2"));
}

TEST_CASE("clogsim run of a 3-D slot: its folder, time series and summary", "[cli][srd3d]") {
  const fs::path out = fs::temp_directory_path() / ("clogsim-3d-slot-" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string text;
  REQUIRE(test::runClogsim("run --set box.lx=10 --set box.ly=16 --set box.lz=6 --set solvent.density=10 "
                           "--set flow.mean_velocity=0.1 --set run.steps=1200 --set output.interval=20 "
                           "--set output.vtk_interval=600 -o " + out.string(),
                           &text, nullptr) == 0);
  for (const char* f : {"config.toml", "timeseries.csv", "summary.txt", "fields.pvd", "fields/fields_000000000600.vti",
                        "fields/fields_000000001200.vti"})
    CHECK(fs::exists(out / f));
  CHECK(has(text, "1200 steps of the 3-D slot"));
  // The flow has settled after the first half (slowest mode ~1 t0 at depth 6):
  // its mean is the series solution's to within the 3-D wall slip and noise.
  const auto at = text.find("mean velocity ");
  REQUIRE(at != std::string::npos);
  const double mean = std::stod(text.substr(at + 14));
  CHECK(mean == Approx(0.1).epsilon(0.08));
  // The config in the folder is the run's: it says box.lz.
  std::ifstream cfg(out / "config.toml");
  std::stringstream ss;
  ss << cfg.rdbuf();
  CHECK(has(ss.str(), "lz = 6"));
  fs::remove_all(out);
}

TEST_CASE("bench srd runs the 3-D slot and prints its figures", "[cli][srd3d]") {
  std::string out;
  REQUIRE(test::runClogsim("bench srd --set box.lx=8 --set box.ly=10 --set box.lz=6 --set flow.mean_velocity=0.05 "
                           "--steps 5 --warmup 1",
                           &out, nullptr) == 0);
  CHECK(has(out, "bench srd (3-D slot): box 8 x 10 x 6, x walls, z walls, 2400 particles"));
  CHECK(has(out, "particle-steps/s:"));
  CHECK(has(out, "cell rotations + thermostat + virtual particles"));
}
