// Damaged checkpoints and run folders: a checkpoint fuzzer (every damaged
// file is refused, or reads back exactly what was written; never a crash),
// resealed edits caught by the checks of the restored state, the fallback to
// an older checkpoint, a restart that rebuilds the series indexes and cuts
// the CSV series back, and a full disk (a small tmpfs; root only).
#include <hdf5.h>
#include <sys/mount.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include "TestSupport.h"
#include "core/Errors.h"
#include "io/Checkpoint.h"
#include "io/StateDigest.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

const std::string kArgs =
    "-q --set box.lx=16 --set box.ly=24 --set solvent.body_force=0.001 --set output.interval=10 "
    "--set output.vtk_interval=50 --set output.field_sample_interval=10 --set run.warmup=40";
const std::string kColloids = " --set colloids.count=6 --set colloids.insert_gap=0.05 --set run.seed=4";

// The state and every partial sum but the profile's error blocks (sized from run.steps).
bool sameContent(const CheckpointData& a, const CheckpointData& b) {
  if (a.step != b.step || a.configToml != b.configToml) return false;
  if (stateDigest(a.step, a.solvent, a.colloids) != stateDigest(b.step, b.solvent, b.colloids)) return false;
  if (a.colloids.fx != b.colloids.fx || a.colloids.fy != b.colloids.fy) return false;
  for (const auto& [name, v] : a.accumulators)
    if (name.rfind("profile.block", 0) != 0 && (!b.accumulators.count(name) || b.accumulators.at(name) != v))
      return false;
  return true;
}

// One damage of a checkpoint's bytes, of kind `kind` (0 ... 7).
std::string damage(std::string bytes, std::mt19937_64& rng, int kind) {
  auto at = [&](std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi - 1)(rng); };
  auto byte = [&] { return static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng)); };
  const std::size_t n = bytes.size(), header = Checkpoint::kHeaderBytes;
  switch (kind) {
    case 0: bytes[at(0, n)] ^= static_cast<char>(1 << at(0, 8)); break;              // one bit anywhere
    case 1: bytes[at(0, 96)] ^= static_cast<char>(1 << at(0, 8)); break;             // the header's text
    case 2: bytes[at(header, header + 512)] ^= static_cast<char>(1 << at(0, 8)); break;  // HDF5's superblock
    case 3: for (std::size_t i = 0, k = at(1, 17), p = at(0, n - 16); i < k; ++i) bytes[p + i] = byte(); break;
    case 4: bytes.resize(at(0, n)); break;                                             // truncated
    case 5: for (std::size_t i = 0, k = at(1, 64); i < k; ++i) bytes += byte(); break;  // extra bytes
    case 6: { const std::size_t p = at(0, n - 4096); std::fill_n(bytes.begin() + p, at(512, 4096), '\0'); break; }
    default: bytes.insert(at(0, n), bytes.substr(at(0, n - 64), 64)); break;          // a repeated chunk
  }
  return bytes;
}

}  // namespace

TEST_CASE("checkpoint fuzzer: a damaged checkpoint is refused, or reads back exactly, never a crash",
          "[checkpoint][fuzz]") {
  const std::string dir = test::tempDir("checkpoint-fuzz");
  const fs::path run = fs::path(dir) / "run";
  REQUIRE(test::runClogsim("run " + kArgs + kColloids + " --set run.steps=60 -o " + run.string()) == 0);
  const std::string path = Checkpoint::find(run.string());
  const std::string good = test::readText(path);
  const CheckpointData original = Checkpoint::read(path);
  const std::string victim = dir + "/victim.h5";
  std::mt19937_64 rng(20261216);
  constexpr int kCases = 1600;
  int refused = 0, identical = 0, unchanged = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < kCases; ++k) {
    const std::string bad = damage(good, rng, k % 8);
    if (bad == good) {
      ++unchanged;
      continue;
    }
    test::writeText(victim, bad);
    try {
      const bool same = sameContent(Checkpoint::read(victim), original);
      INFO("case " << k << " (kind " << k % 8 << ") was read, and differs from what was written");
      REQUIRE(same);
      ++identical;
    } catch (const IoError& e) {
      const std::string what = e.what();
      INFO("case " << k << ": " << what);
      REQUIRE(what.rfind("checkpoint '" + victim + "': ", 0) == 0);
      REQUIRE(what.find('\n') == std::string::npos);
      ++refused;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("checkpoint fuzzer: %d cases in %.2f s: %d refused, %d read back identical, %d left the bytes as "
              "they were\n", kCases, seconds, refused, identical, unchanged);
  CHECK(refused > kCases * 9 / 10);
}

namespace {

// Rewrites one 1-D float64 dataset of a checkpoint with HDF5, then a header
// with the checksum of the edited bytes: a deliberate, well-formed edit.
void editArray(const std::string& path, const char* name, const std::function<void(std::vector<double>&)>& edit) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t ds = H5Dopen2(f, name, H5P_DEFAULT);
  REQUIRE(ds >= 0);
  const hid_t space = H5Dget_space(ds);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<double> v(n);
  REQUIRE(H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
  edit(v);
  REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
  H5Sclose(space);
  H5Dclose(ds);
  H5Fclose(f);
  test::resealCheckpoint(path);
}

void expectRefused(const fs::path& run, const std::string& expect) {
  const auto before = test::snapshot(run);
  std::string err;
  const int rc = test::runClogsim("run -q --restart " + (run / "checkpoints" / "checkpoint_000000000060.h5").string() +
                                      " --set run.steps=100",
                                  nullptr, &err);
  INFO("stderr: " << err);
  CHECK(rc == 3);
  CHECK(test::lineCount(err) == 1);
  CHECK(err.rfind("clogsim: error: checkpoint '", 0) == 0);
  CHECK(err.find(expect) != std::string::npos);
  CHECK(test::snapshot(run) == before);
}

}  // namespace

TEST_CASE("a well-formed checkpoint whose state does not fit its config is refused, nothing changed",
          "[checkpoint]") {
  const std::string dir = test::tempDir("checkpoint-state-checks");
  const fs::path run = fs::path(dir) / "run";
  REQUIRE(test::runClogsim("run " + kArgs + kColloids + " --set run.steps=60 -o " + run.string()) == 0);
  const std::string ckpt = "checkpoints/checkpoint_000000000060.h5";
  auto edited = [&](const std::string& name, const char* array, std::function<void(std::vector<double>&)> edit) {
    const fs::path copy = fs::path(dir) / name;
    fs::copy(run, copy, fs::copy_options::recursive);
    editArray((copy / ckpt).string(), array, edit);
    return copy;
  };
  expectRefused(edited("outside", "solvent/x", [](auto& v) { v[7] = 1e9; }), "solvent particle 7 lies outside the box");
  expectRefused(edited("nan", "solvent/vy", [](auto& v) { v[3] = std::nan(""); }), "not a finite number");
  expectRefused(edited("disc", "colloids/y", [](auto& v) { v[2] = -1.0; }), "colloid 2 lies outside the box");
  expectRefused(edited("radius", "colloids/radius", [](auto& v) { v[0] *= 2.0; }), "radius or mass");
  expectRefused(edited("force", "colloids/fx", [](auto& v) { v[1] = INFINITY; }), "not a finite number");
  // Without the reseal the checksum is what refuses it.
  const fs::path flipped = fs::path(dir) / "flipped";
  fs::copy(run, flipped, fs::copy_options::recursive);
  std::string bytes = test::readText((flipped / ckpt).string());
  bytes[bytes.size() / 2] ^= 0x10;
  test::writeText((flipped / ckpt).string(), bytes);
  expectRefused(flipped, "its checksum does not match");
}

TEST_CASE("a damaged newest checkpoint: the restart falls back to the older one and continues exactly",
          "[checkpoint]") {
  const std::string dir = test::tempDir("checkpoint-fallback");
  const fs::path run = fs::path(dir) / "run", straight = fs::path(dir) / "straight";
  const std::string args = kArgs + " --set output.checkpoint_interval=60";
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=120 -o " + run.string()) == 0);
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=180 -o " + straight.string()) == 0);
  const fs::path newest = run / "checkpoints" / "checkpoint_000000000120.h5";
  const fs::path older = run / "checkpoints" / "checkpoint_000000000060.h5";
  std::string bytes = test::readText(newest.string());
  bytes[bytes.size() / 3] ^= 0x01;
  test::writeText(newest.string(), bytes);

  SECTION("the older one is used, with a warning naming both") {
    std::string err;
    REQUIRE(test::runClogsim("run -q --restart " + run.string() + " --set run.steps=180", nullptr, &err) == 0);
    INFO("stderr: " << err);
    CHECK(err.find("clogsim: warning: checkpoint '" + newest.string() + "': damaged") != std::string::npos);
    CHECK(err.find("continuing from the older checkpoint '" + older.string() + "' (step 60)") != std::string::npos);
    CHECK(fs::exists(newest.string() + ".refused"));
    const std::string end = "checkpoints/checkpoint_000000000180.h5";
    CHECK(sameContent(Checkpoint::read((run / end).string()), Checkpoint::read((straight / end).string())));
    CHECK(test::dataRows(run / "timeseries.csv") == test::dataRows(straight / "timeseries.csv"));
    CHECK(test::readText((run / "fields.pvd").string()) == test::readText((straight / "fields.pvd").string()));
  }
  SECTION("with both damaged nothing is usable: one line, nothing changed") {
    std::string old = test::readText(older.string());
    old[old.size() / 2] ^= 0x01;
    test::writeText(older.string(), old);
    const auto before = test::snapshot(run);
    std::string err;
    CHECK(test::runClogsim("run -q --restart " + run.string() + " --set run.steps=180", nullptr, &err) == 3);
    INFO("stderr: " << err);
    CHECK(test::lineCount(err) == 1);
    CHECK(err.rfind("clogsim: error: restart: no usable checkpoint in '" + run.string() + "'", 0) == 0);
    CHECK(test::snapshot(run) == before);
  }
}

TEST_CASE("a restart rebuilds the series index from the files, cuts the CSV back, removes temporaries",
          "[checkpoint]") {
  const std::string dir = test::tempDir("restart-rebuilds");
  const fs::path run = fs::path(dir) / "run", straight = fs::path(dir) / "straight";
  const std::string args = kArgs + " --set output.checkpoint_interval=0";
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=120 -o " + run.string()) == 0);
  REQUIRE(test::runClogsim("run " + args + " --set run.steps=220 -o " + straight.string()) == 0);
  test::writeText((run / "fields.pvd").string(), "<VTKFile garbled");
  {
    std::ofstream csv(run / "timeseries.csv", std::ios::app);
    csv << "130,1,2\n" << "this is not a row\n" << "140,0.5,nan,1";  // wrong width, foreign, cut short
  }
  test::writeText((run / "fields" / "fields_000000000150.vti").string(), "from an abandoned future");
  test::writeText((run / "timeseries.csv.tmp.4242").string(), "half");
  test::writeText((run / "checkpoints" / "checkpoint_000000000999.h5.tmp.77").string(), "half");
  std::string err;
  REQUIRE(test::runClogsim("run -q --restart " + run.string() + " --set run.steps=220", nullptr, &err) == 0);
  INFO("stderr: " << err);
  CHECK(err.find("'" + (run / "fields.pvd").string() + "' did not list the fields files on disk") != std::string::npos);
  CHECK(err.find("dropped 3 lines that are not a row of this series") != std::string::npos);
  CHECK(err.find("removed 2 temporary files") != std::string::npos);
  CHECK(!fs::exists(run / "timeseries.csv.tmp.4242"));
  CHECK(!fs::exists(run / "checkpoints" / "checkpoint_000000000999.h5.tmp.77"));
  CHECK(test::dataRows(run / "timeseries.csv") == test::dataRows(straight / "timeseries.csv"));
  CHECK(test::readText((run / "fields.pvd").string()) == test::readText((straight / "fields.pvd").string()));
  const bool sameFile = test::readText((run / "fields/fields_000000000150.vti").string()) ==
                        test::readText((straight / "fields/fields_000000000150.vti").string());
  CHECK(sameFile);
}

namespace {

// A tmpfs of `size` mounted at `dir` for the life of the object (root only).
class SmallDisk {
 public:
  SmallDisk(const std::string& dir, const std::string& size) : dir_(dir) {
    mounted_ = ::geteuid() == 0 && ::mount("tmpfs", dir.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool grow(const std::string& size) {
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, ("size=" + size).c_str()) == 0;
  }

 private:
  std::string dir_;
  bool mounted_ = false;
};

}  // namespace

TEST_CASE("a full disk: one line naming the file and the free space, and the run continues once there is room",
          "[checkpoint][disk]") {
  const std::string dir = test::tempDir("full-disk");
  const fs::path disk = fs::path(dir) / "disk";
  fs::create_directories(disk);
  SmallDisk small(disk.string(), "1200k");
  if (!small.mounted()) {
    WARN("not root, or tmpfs cannot be mounted here: the full-disk test did not run");
    return;
  }
  const fs::path run = disk / "run", straight = fs::path(dir) / "straight";
  const std::string args = "-q --set box.lx=40 --set box.ly=60 --set output.vtk_interval=50 "
                           "--set output.checkpoint_interval=50 --set run.steps=400";
  std::string err;
  const int rc = test::runClogsim("run " + args + " -o " + run.string(), nullptr, &err);
  INFO("stderr: " << err);
  REQUIRE(rc == 3);  // not a signal (-1), not a crash at exit
  CHECK(test::lineCount(err) == 1);
  CHECK(err.rfind("clogsim: error: ", 0) == 0);
  CHECK(err.find("No space left on device (the disk is full: ") != std::string::npos);
  CHECK(err.find(" MB free of 1.2 MB; free some space and continue with --restart)") != std::string::npos);
  REQUIRE(small.grow("64m"));
  REQUIRE(test::runClogsim("run -q --restart " + run.string(), nullptr, &err) == 0);
  REQUIRE(test::runClogsim("run " + args + " -o " + straight.string()) == 0);
  const std::string end = "checkpoints/checkpoint_000000000400.h5";
  CHECK(sameContent(Checkpoint::read((run / end).string()), Checkpoint::read((straight / end).string())));
  CHECK(test::dataRows(run / "timeseries.csv") == test::dataRows(straight / "timeseries.csv"));
}
