// HDF5 checkpoints and restart: a restarted run continues exactly,
// signals leave a checkpoint, a kill during a write leaves the previous one,
// and bad checkpoints are refused with one line and nothing overwritten.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "TestSupport.h"
#include "io/Checkpoint.h"
#include "io/StateDigest.h"
#include "core/Files.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {
// A small 3-D slot (solvent only) with its field series.
constexpr const char* kSlotArgs =
    "--set box.lx=8 --set box.ly=12 --set box.lz=6 --set solvent.density=10 --set flow.mean_velocity=0.1 "
    "--set output.interval=10 --set output.vtk_interval=50 --set output.field_sample_interval=10";
}  // namespace

namespace {

// A small capillary with every output on, at intervals that do not divide the
// restart step (sorting every 20, field files every 50 averaging samples every
// 10: the stop at 110 falls mid-average).
const std::string kArgs =
    "-q --set box.lx=16 --set box.ly=24 --set solvent.body_force=0.001 --set output.interval=10 "
    "--set output.vtk_interval=50 --set output.field_sample_interval=10 --set output.checkpoint_interval=0 "
    "--set run.warmup=40";

// Solvent, colloids (every array, empty without colloids) and the partial field sums, bitwise.
void requireSameState(const CheckpointData& a, const CheckpointData& b) {
  REQUIRE(a.step == b.step);
  CHECK(a.solvent.x == b.solvent.x);  // bitwise: operator== on doubles, no tolerance
  CHECK(a.solvent.y == b.solvent.y);
  CHECK(a.solvent.vx == b.solvent.vx);
  CHECK(a.solvent.vy == b.solvent.vy);
  CHECK(a.z == b.z);  // 3-D slot (empty in 2-D)
  CHECK(a.vz == b.vz);
  const Colloids &ca = a.colloids, &cb = b.colloids;
  REQUIRE(ca.size() == cb.size());
  CHECK(ca.x == cb.x);
  CHECK(ca.y == cb.y);
  CHECK(ca.vx == cb.vx);
  CHECK(ca.vy == cb.vy);
  CHECK(ca.fx == cb.fx);
  CHECK(ca.fy == cb.fy);
  CHECK(ca.mass == cb.mass);
  CHECK(ca.radius == cb.radius);
  CHECK(ca.state == cb.state);
  CHECK(ca.id == cb.id);
  CHECK(ca.attachStep == cb.attachStep);
  CHECK(a.colloidZ == b.colloidZ);  // 3-D slot's spheres (empty otherwise)
  CHECK(a.colloidVz == b.colloidVz);
  CHECK(a.colloidFz == b.colloidFz);
  // The partial field averages too. (The profile's error blocks are sized from
  // run.steps, which a restart may raise, so those are not compared.)
  for (const auto& [name, v] : a.accumulators)
    if (name.rfind("fields.", 0) == 0) {
      INFO("accumulator " << name);
      REQUIRE(b.accumulators.count(name) == 1);
      CHECK(v == b.accumulators.at(name));
    }
}

// `args` run for 220 steps straight into dir/straight<threads>, and for 110
// steps, then continued by a restart to 220, into dir/split<threads>.
struct SplitRun {
  fs::path straight, split;
  CheckpointData atEnd, splitAtEnd, splitAtHalf;
};

SplitRun runStraightAndSplit(const std::string& dir, const std::string& args, int threads) {
  SplitRun r;
  r.straight = fs::path(dir) / ("straight" + std::to_string(threads));
  r.split = fs::path(dir) / ("split" + std::to_string(threads));
  const std::string t = " --threads " + std::to_string(threads);
  REQUIRE(test::runClogsim("run " + args + t + " --set run.steps=220 -o " + r.straight.string()) == 0);
  REQUIRE(test::runClogsim("run " + args + t + " --set run.steps=110 -o " + r.split.string()) == 0);
  r.splitAtHalf = Checkpoint::read(Checkpoint::pathFor(r.split.string(), 110));
  REQUIRE(test::runClogsim("run -q --restart " + r.split.string() + t + " --set run.steps=220") == 0);
  r.atEnd = Checkpoint::read(Checkpoint::pathFor(r.straight.string(), 220));
  r.splitAtEnd = Checkpoint::read(Checkpoint::pathFor(r.split.string(), 220));
  return r;
}

}  // namespace

TEST_CASE("restart is exact: N straight == N/2 + checkpoint + restart + N/2, on 1 and 2 threads",
          "[checkpoint]") {
  const std::string dir = test::tempDir("restart-exact");
  std::map<int, CheckpointData> straightByThreads;
  for (int threads : {1, 2}) {
    INFO("threads: " << threads);
    const SplitRun r = runStraightAndSplit(dir, kArgs, threads);
    const fs::path &a = r.straight, &b = r.split;
    requireSameState(r.atEnd, r.splitAtEnd);
    // The outputs continue rather than restart: same rows, same files after the stop.
    CHECK(test::dataRows(a / "timeseries.csv") == test::dataRows(b / "timeseries.csv"));
    CHECK(test::readText(a / "profile.csv") == test::readText(b / "profile.csv"));
    CHECK(test::readText(a / "fields.pvd") == test::readText(b / "fields.pvd"));
    for (const char* f : {"fields/fields_000000000150.vti", "fields/fields_000000000200.vti"})
      CHECK(test::readText(a / f) == test::readText(b / f));
    straightByThreads[threads] = r.atEnd;
  }
  requireSameState(straightByThreads[1], straightByThreads[2]);
}

namespace {

// A 20 x 60 capillary with sticky walls, twelve discs (inserted as close as
// 0.05 a0 to the walls; with seed 4 one sticks before and one after the
// restart step: which discs stick when is trajectory detail) and a
// strong body force, every output on (colloid and deposit series too), at
// intervals that do not divide the restart step.
const std::string kColloidArgs =
    "-q --set box.lx=20 --set box.ly=60 --set solvent.body_force=0.01 --set colloids.count=12 "
    "--set colloids.insert_gap=0.05 --set run.seed=4 "
    "--set output.interval=10 --set output.vtk_interval=50 --set output.field_sample_interval=10 "
    "--set output.checkpoint_interval=0 --set run.warmup=40";

int stuck(const Colloids& c) {
  return static_cast<int>(std::count(c.state.begin(), c.state.end(), ColloidState::Wall));
}

}  // namespace

TEST_CASE("colloid restart is exact: solvent and colloids bitwise, series continued, on 1 and 2 threads",
          "[checkpoint][colloids]") {
  const std::string dir = test::tempDir("restart-colloids");
  std::map<int, CheckpointData> straightByThreads;
  for (int threads : {1, 2}) {
    INFO("threads: " << threads);
    const SplitRun r = runStraightAndSplit(dir, kColloidArgs, threads);
    const fs::path &a = r.straight, &b = r.split;
    const CheckpointData &ca = r.atEnd, &half = r.splitAtHalf;
    REQUIRE(ca.colloids.size() == 12);
    requireSameState(ca, r.splitAtEnd);
    // Something happened in both halves: discs moved, and discs stuck to the walls.
    CHECK(half.colloids.x != ca.colloids.x);
    INFO("stuck at 110: " << stuck(half.colloids) << ", at 220: " << stuck(ca.colloids));
    CHECK(stuck(ca.colloids) > 0);
    CHECK(test::dataRows(a / "timeseries.csv") == test::dataRows(b / "timeseries.csv"));
    CHECK(test::dataRows(a / "coverage.csv") == test::dataRows(b / "coverage.csv"));
    // Files written after the restart (earlier ones hold the first half's run.steps in Config).
    for (const char* f : {"fields.pvd", "colloids.pvd", "deposits.pvd", "colloids/colloids_000000000150.vtu",
                          "colloids/colloids_000000000200.vtu", "deposits/deposits_000000000150.vti",
                          "deposits/deposits_000000000200.vti", "fields/fields_000000000200.vti"}) {
      INFO("file " << f);
      const bool same = test::readText(a / f) == test::readText(b / f);  // not CHECK(a == b): binary text in the report
      CHECK(same);
    }
    straightByThreads[threads] = ca;
  }
  requireSameState(straightByThreads[1], straightByThreads[2]);
}

TEST_CASE("a run that stops once settled stops at the same step after a restart", "[checkpoint][colloids]") {
  // The colloid capillary above settles (every disc deposited, k/k0 steady
  // over 10 rows) at step 1450; the split run is stopped at 1400, inside the
  // two windows the detector compares, so the restart must bring its rows back.
  const std::string dir = test::tempDir("restart-settled");
  const std::string args = kColloidArgs +
                           " --set output.vtk_interval=0 --set run.stop_when_settled=true --set run.settle_window=100"
                           " --set run.settle_tolerance=0.2 --set flow.k0=given --set flow.k0_value=1";
  const fs::path straight = fs::path(dir) / "straight", split = fs::path(dir) / "split";
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=20000 -o " + straight.string()) == 0);
  const std::string summary = test::readText(straight / "summary.txt");
  INFO(summary);
  REQUIRE(summary.find("stopped at step 1450 of 20000: settled") != std::string::npos);
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=1400 -o " + split.string()) == 0);
  REQUIRE(test::runClogsim("run -q --restart " + split.string() + " --set run.steps=20000") == 0);
  CHECK(test::readText(split / "summary.txt").find("stopped at step 1450 of 20000: settled") != std::string::npos);
  CHECK(test::dataRows(straight / "timeseries.csv") == test::dataRows(split / "timeseries.csv"));
  requireSameState(Checkpoint::read(Checkpoint::find(straight.string())),
                   Checkpoint::read(Checkpoint::find(split.string())));
}

namespace {

// A long run of `args` stopped by SIGTERM half a second after it started
// writing (not a fixed delay: a loaded machine starts slowly), continued by 30 steps,
// against the same number of steps straight.
void sigtermContinuesExactly(const std::string& name, const std::string& args) {
  const std::string dir = test::tempDir(name);
  const fs::path run = fs::path(dir) / "run";
  const std::string cmd = std::string(CLOGSIM_BINARY) + " run " + args + " --set run.steps=100000000 -o " +
                          run.string() + " 2>" + dir +
                          "/err & pid=$!; i=0; until [ -f " + run.string() +
                          "/timeseries.csv ] || [ $i -gt 1200 ]; do sleep 0.05; i=$((i+1)); done; sleep 0.5; "
                          "kill -TERM $pid; wait $pid; echo $? >" + dir + "/rc";
  REQUIRE(std::system(cmd.c_str()) == 0);
  CHECK(test::readText(fs::path(dir) / "rc") == "143\n");  // 128 + SIGTERM, after writing the checkpoint
  const std::string err = test::readText(fs::path(dir) / "err");
  INFO("stderr: " << err);
  CHECK(err.find("--restart") != std::string::npos);
  const CheckpointData stopped = Checkpoint::read(Checkpoint::find(run.string()));
  REQUIRE(stopped.step > 0);
  const std::string steps = std::to_string(stopped.step + 30);
  REQUIRE(test::runClogsim("run -q --restart " + run.string() + " --set run.steps=" + steps) == 0);
  const fs::path straight = fs::path(dir) / "straight";
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=" + steps + " -o " + straight.string()) == 0);
  requireSameState(Checkpoint::read(Checkpoint::find(run.string())),
                   Checkpoint::read(Checkpoint::find(straight.string())));
  CHECK(test::dataRows(run / "timeseries.csv") == test::dataRows(straight / "timeseries.csv"));
}

}  // namespace

TEST_CASE("SIGTERM leaves a checkpoint from which the run continues exactly", "[checkpoint]") {
  sigtermContinuesExactly("sigterm", "-q --set box.lx=40 --set box.ly=60 --set output.vtk_interval=500 "
                                     "--set output.checkpoint_interval=0");
}

TEST_CASE("SIGTERM of a colloid run leaves a checkpoint from which it continues exactly",
          "[checkpoint][colloids]") {
  sigtermContinuesExactly("sigterm-colloids",
                          "-q --set box.lx=20 --set box.ly=60 --set solvent.body_force=0.01 "
                          "--set colloids.count=8 --set output.vtk_interval=500 --set output.checkpoint_interval=0");
}

TEST_CASE("SIGTERM of a 3-D slot run leaves a checkpoint from which it continues exactly", "[checkpoint][srd3d]") {
  sigtermContinuesExactly("sigterm-slot", "-q " + std::string(kSlotArgs) + " --set output.checkpoint_interval=0");
}

TEST_CASE("a 3-D slot run split at a checkpoint ends bitwise equal to a straight one", "[checkpoint][srd3d]") {
  // 130 steps (checkpoints at 60, 120 and 130), then continued to 210 with a
  // longer run.steps: the same particles, sums, time series, field files and summary.
  const std::string dir = test::tempDir("restart-slot");
  const std::string args = std::string(kSlotArgs) + " --set output.checkpoint_interval=60";
  const fs::path straight = fs::path(dir) / "straight", split = fs::path(dir) / "split";
  REQUIRE(test::runClogsim("run -q " + args + " --set run.steps=210 -o " + straight.string()) == 0);
  REQUIRE(test::runClogsim("run -q " + args + " --set run.steps=130 -o " + split.string()) == 0);
  CHECK(Checkpoint::read(Checkpoint::find(split.string())).step == 130);
  REQUIRE(test::runClogsim("run -q --restart " + split.string() + " --set run.steps=210") == 0);
  const CheckpointData a = Checkpoint::read(Checkpoint::find(straight.string()));
  REQUIRE(a.z.size() == a.solvent.x.size());
  const CheckpointData b = Checkpoint::read(Checkpoint::find(split.string()));
  requireSameState(a, b);
  // The field averages' partial sums: one sample (step 210) since the file of step 200.
  REQUIRE(a.accumulators.count("slot_fields.samples") == 1);
  CHECK(a.accumulators.at("slot_fields.samples") == std::vector<double>{1.0});
  CHECK(a.accumulators == b.accumulators);
  // clogsim inspect's digest covers the depth: equal here, different once z moves.
  CHECK(stateDigest(a.step, a.solvent, a.colloids, &a.z, &a.vz) == stateDigest(b.step, b.solvent, b.colloids, &b.z, &b.vz));
  std::vector<double> moved = a.z;
  moved[7] = std::nextafter(moved[7], 0.0);
  CHECK(stateDigest(a.step, a.solvent, a.colloids, &moved, &a.vz) != stateDigest(a.step, a.solvent, a.colloids, &a.z, &a.vz));
  CHECK(test::dataRows(straight / "timeseries.csv") == test::dataRows(split / "timeseries.csv"));
  const std::string s1 = test::readText(straight / "summary.txt"), s2 = test::readText(split / "summary.txt");
  CHECK(s1.substr(s1.find("mean velocity")) == s2.substr(s2.find("mean velocity")));
  CHECK(test::readText(straight / "fields.pvd") == test::readText(split / "fields.pvd"));
}

TEST_CASE("a 3-D slot run with spheres split at a checkpoint ends bitwise equal to a straight one",
          "[checkpoint][spheres3d]") {
  const std::string dir = test::tempDir("restart-spheres");
  const std::string args = std::string(kSlotArgs) + " --set colloids.count=3 --set output.checkpoint_interval=60";
  const fs::path straight = fs::path(dir) / "straight", split = fs::path(dir) / "split";
  REQUIRE(test::runClogsim("run -q " + args + " --set run.steps=150 -o " + straight.string()) == 0);
  REQUIRE(test::runClogsim("run -q " + args + " --set run.steps=90 -o " + split.string()) == 0);
  REQUIRE(test::runClogsim("run -q --restart " + split.string() + " --set run.steps=150") == 0);
  const CheckpointData a = Checkpoint::read(Checkpoint::find(straight.string()));
  REQUIRE(a.colloids.size() == 3);
  REQUIRE(a.colloidZ.size() == 3);
  requireSameState(a, Checkpoint::read(Checkpoint::find(split.string())));
  CHECK(test::dataRows(straight / "timeseries.csv") == test::dataRows(split / "timeseries.csv"));
  CHECK(test::readText(straight / "spheres.pvd") == test::readText(split / "spheres.pvd"));
  CHECK(test::readText(straight / "timeseries.csv").find("open_fraction") != std::string::npos);
  CHECK(test::readText(straight / "coverage.csv") == test::readText(split / "coverage.csv"));
}

TEST_CASE("SIGKILL during checkpoint writes leaves the previous checkpoint loadable", "[checkpoint]") {
  const std::string dir = test::tempDir("sigkill");
  const fs::path run = fs::path(dir) / "run";
  // A checkpoint every step of a 1.6 MB-per-array state: most of the time is spent writing one.
  const std::string cmd =
      std::string(CLOGSIM_BINARY) +
      " run -q --set box.lx=200 --set box.ly=200 "
      "--set output.vtk_interval=0 --set output.checkpoint_interval=1 --set run.steps=100000 -o " +
      run.string() + " & pid=$!; i=0; until ls " + run.string() +
      "/checkpoints/*.h5 >/dev/null 2>&1 || [ $i -gt 1200 ]; do sleep 0.05; i=$((i+1)); done; sleep 1; "
      "kill -KILL $pid; wait $pid; true";
  REQUIRE(std::system(cmd.c_str()) == 0);
  bool tmpLeft = false;
  int complete = 0;
  for (const auto& e : fs::directory_iterator(Checkpoint::folder(run.string()))) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp.") != std::string::npos) {
      tmpLeft = true;
      continue;
    }
    CHECK_NOTHROW(Checkpoint::read(e.path().string()));
    ++complete;
  }
  INFO("a half-written temporary checkpoint was left: " << tmpLeft);
  REQUIRE(complete >= 1);
  // The oldest is pruned after the newest is in place: a kill between the
  // rename and the prune leaves one more than kKeep, all complete.
  REQUIRE(complete <= Checkpoint::kKeep + 1);
  const CheckpointData last = Checkpoint::read(Checkpoint::find(run.string()));
  REQUIRE(test::runClogsim("run -q --restart " + run.string() + " --set run.steps=" +
                           std::to_string(last.step + 2) + " --set output.checkpoint_interval=0") == 0);
  CHECK(Checkpoint::read(Checkpoint::find(run.string())).step == last.step + 2);
}

namespace {

// Runs a restart that must fail: one line naming `expect`, non-zero exit, the folder untouched.
void expectRestartRejected(const fs::path& run, const std::string& args, const std::string& expect) {
  const auto before = test::snapshot(run);
  std::string err;
  const int rc = test::runClogsim("run -q --restart " + args, nullptr, &err);
  INFO("args: " << args << "\nstderr: " << err);
  CHECK(rc != 0);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.find("clogsim: error:") == 0);
  CHECK(err.find(expect) != std::string::npos);
  CHECK(test::snapshot(run) == before);
}

void setFormatVersion(const std::string& path, int version) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t a = H5Aopen(f, "format_version", H5P_DEFAULT);
  REQUIRE(a >= 0);
  REQUIRE(H5Awrite(a, H5T_NATIVE_INT, &version) >= 0);
  H5Aclose(a);
  H5Fclose(f);
  test::resealCheckpoint(path);
}

}  // namespace

TEST_CASE("bad checkpoints and contradicting command lines are refused, nothing overwritten",
          "[checkpoint]") {
  const std::string dir = test::tempDir("bad-checkpoints");
  const fs::path run = fs::path(dir) / "run";
  REQUIRE(test::runClogsim("run " + kArgs + " --set run.steps=60 -o " + run.string()) == 0);
  const std::string ckpt = Checkpoint::find(run.string());

  expectRestartRejected(run, run.string() + " --set solvent.alpha_deg=130", "solvent.alpha_deg = 130.0");
  expectRestartRejected(run, run.string() + " --set box.lx=17", "a restart may change only");
  expectRestartRejected(run, run.string(), "nothing to continue");
  expectRestartRejected(run, run.string() + " --set run.steps=100 -o " + dir + "/elsewhere", "drop --output");

  // A copy of the run with a damaged newest checkpoint, one broken way at a time.
  auto damaged = [&](const std::string& name, auto damage) {
    const fs::path copy = fs::path(dir) / name;
    fs::copy(run, copy, fs::copy_options::recursive);
    const std::string c = (copy / fs::relative(ckpt, run)).string();
    damage(c);
    return copy;
  };
  const fs::path truncated =
      damaged("truncated", [](const std::string& c) { fs::resize_file(c, fs::file_size(c) / 2); });
  expectRestartRejected(truncated, truncated.string() + " --set run.steps=100", "truncated");
  const fs::path text = damaged("text", [](const std::string& c) { std::ofstream(c) << "not hdf5\n"; });
  expectRestartRejected(text, text.string() + " --set run.steps=100", "not a clogsim checkpoint");
  const fs::path foreign = damaged("foreign", [](const std::string& c) {
    const hid_t f = H5Fcreate(c.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(f);
  });
  expectRestartRejected(foreign, foreign.string() + " --set run.steps=100", "not a clogsim checkpoint");
  const fs::path version = damaged("version", [](const std::string& c) { setFormatVersion(c, 99); });
  expectRestartRejected(version, version.string() + " --set run.steps=100", "checkpoint format version 99");
  const fs::path v1 = damaged("version1", [](const std::string& c) { setFormatVersion(c, 1); });
  expectRestartRejected(v1, v1.string() + " --set run.steps=100", "checkpoint format version 1, this clogsim reads 2 and 3");
  const fs::path noColloids = damaged("no-colloids", [](const std::string& c) {
    const hid_t f = H5Fopen(c.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    REQUIRE(H5Ldelete(f, "colloids", H5P_DEFAULT) >= 0);
    H5Fclose(f);
    test::resealCheckpoint(c);
  });
  expectRestartRejected(noColloids, noColloids.string() + " --set run.steps=100", "no group /colloids");
  expectRestartRejected(run, (fs::path(dir) / "missing").string(), "neither a run folder nor a checkpoint");
}
