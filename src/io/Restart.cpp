#include "io/Restart.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include "colloids/ColloidInsertion.h"
#include "colloids/SphereInsertion.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "io/Checkpoint.h"
#include "io/ConfigFile.h"
#include "io/ConfigKeys.h"
#include "io/ConfigValidation.h"

namespace clogsim {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& what) {
  throw IoError("checkpoint '" + path + "': " + what);
}

bool inside(double v, double hi) { return std::isfinite(v) && v >= 0.0 && v <= hi; }

bool allFinite(const std::vector<double>& v) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// z, vz: a 3-D slot's depth and its velocity (empty in 2-D).
void checkSolvent(const SolventParticles& s, const std::vector<double>& z, const std::vector<double>& vz,
                  const Config& c, const std::string& path) {
  if (s.size() != solventParticleCount(c))
    refuse(path, "holds " + std::to_string(s.size()) + " solvent particles, its config " +
                     std::to_string(solventParticleCount(c)));
  if (c.box.threeD() != !z.empty())
    refuse(path, z.empty() ? "its config is a 3-D slot but it holds no /solvent/z"
                           : "it holds /solvent/z but its config is 2-D");
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!inside(s.x[i], c.box.lx) || !inside(s.y[i], c.box.ly) || (!z.empty() && !inside(z[i], c.box.lz)))
      refuse(path, "solvent particle " + std::to_string(i) + " lies outside the box");
  if (!allFinite(s.vx) || !allFinite(s.vy) || !allFinite(vz))
    refuse(path, "a solvent velocity is not a finite number");
}

// z, vz, fz: the spheres' depth, its velocity and force (3-D slot; else empty).
void checkColloids(const Colloids& col, const std::vector<double>& z, const std::vector<double>& vz,
                   const std::vector<double>& fz, const Config& c, std::uint64_t step, const std::string& path) {
  const std::size_t n = col.size();
  if (n != colloidCount(c))
    refuse(path, "holds " + std::to_string(n) + " colloids, its config " + std::to_string(colloidCount(c)));
  if (n == 0) return;
  if (c.box.threeD() != !z.empty())
    refuse(path, z.empty() ? "its config is a 3-D slot but it holds no /colloids/z"
                           : "it holds /colloids/z but its config is 2-D");
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!inside(z[i], c.box.lz)) refuse(path, "sphere " + std::to_string(i) + " lies outside the slot");
  if (!allFinite(vz) || !allFinite(fz)) refuse(path, "a sphere velocity or force is not a finite number");
  const double radius = 0.5 * c.colloids.diameter;
  const double mass = c.box.threeD() ? sphereMass(c.colloids, c.solvent) : discMass(c.colloids, c.solvent);
  std::vector<bool> seen(n, false);
  const auto mdSteps = static_cast<std::int64_t>(step) * c.colloids.mdSteps;
  for (std::size_t i = 0; i < n; ++i) {
    if (!inside(col.x[i], c.box.lx) || !inside(col.y[i], c.box.ly))
      refuse(path, "colloid " + std::to_string(i) + " lies outside the box");
    if (std::abs(col.radius[i] - radius) > 1e-12 * radius || std::abs(col.mass[i] - mass) > 1e-12 * mass)
      refuse(path, "colloid " + std::to_string(i) + "'s radius or mass differs from its config's");
    if (col.id[i] >= n || seen[col.id[i]]) refuse(path, "the colloid ids are not 0 ... " + std::to_string(n - 1));
    seen[col.id[i]] = true;
    if (col.attachStep[i] < -1 || col.attachStep[i] > mdSteps)
      refuse(path, "colloid " + std::to_string(i) + " stuck at MD step " + std::to_string(col.attachStep[i]) +
                       ", after the checkpoint's");
  }
  for (const auto* v : {&col.vx, &col.vy, &col.fx, &col.fy})
    if (!allFinite(*v)) refuse(path, "a colloid velocity or force is not a finite number");
}

// One checkpoint read, its config parsed and validated, its state checked against it.
struct Verified {
  CheckpointData data;
  Config saved;
};

Verified readVerified(const std::string& path) {
  Verified v;
  v.data = Checkpoint::read(path);
  try {
    loadConfigText(v.saved, v.data.configToml, path);
    validate(v.saved);
  } catch (const ConfigError& e) {
    refuse(path, std::string("its stored config is not valid: ") + e.what());
  }
  checkSolvent(v.data.solvent, v.data.z, v.data.vz, v.saved, path);
  checkColloids(v.data.colloids, v.data.colloidZ, v.data.colloidVz, v.data.colloidFz, v.saved, v.data.step, path);
  return v;
}

// The newest checkpoint of the run that passes every check; the refused ones
// are named on stderr. A checkpoint file given by name has no fallback.
Verified newestGood(const std::string& arg, Restart& r) {
  if (fs::is_regular_file(arg) || !fs::is_directory(arg)) {
    r.checkpoint = Checkpoint::find(arg);
    return readVerified(r.checkpoint);
  }
  std::vector<std::string> all = Checkpoint::all(arg);
  if (all.empty()) Checkpoint::find(arg);  // throws: no checkpoint
  std::string why;
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    try {
      Verified v = readVerified(*it);
      r.checkpoint = *it;
      if (!r.refused.empty())
        std::fprintf(stderr, "clogsim: warning: %s; continuing from the older checkpoint '%s' (step %llu)\n",
                     why.c_str(), it->c_str(), static_cast<unsigned long long>(v.data.step));
      return v;
    } catch (const IoError& e) {
      why += (why.empty() ? "" : "; ") + std::string(e.what());
      r.refused.push_back(*it);
    }
  }
  throw IoError("restart: no usable checkpoint in '" + arg + "': " + why);
}

}  // namespace

Restart openRestart(const std::string& arg, const std::function<void(Config&)>& commandLine) {
  Restart r;
  Verified v = newestGood(arg, r);
  r.runDir = fs::is_regular_file(arg) ? fs::path(r.checkpoint).parent_path().parent_path().string() : arg;
  if (!v.data.verified)
    std::fprintf(stderr, "clogsim: warning: checkpoint '%s' was written before checkpoints carried a checksum: "
                         "its content cannot be verified\n", r.checkpoint.c_str());
  r.config = v.saved;
  commandLine(r.config);
  validate(r.config);
  for (const KeyChange& change : changedKeys(v.saved, r.config))
    if (!config::findKey(change.key).restartMayChange)
      throw ConfigError("the command line sets " + change.key + " = " + change.after + " but checkpoint '" +
                        r.checkpoint + "' was run with " + change.before + "; a restart may change only " +
                        config::restartKeysText());
  r.state.config = r.config;
  r.state.solvent = std::move(v.data.solvent);
  r.state.colloids = std::move(v.data.colloids);
  r.state.step = v.data.step;
  r.z = std::move(v.data.z);
  r.vz = std::move(v.data.vz);
  r.colloidZ = std::move(v.data.colloidZ);
  r.colloidVz = std::move(v.data.colloidVz);
  r.colloidFz = std::move(v.data.colloidFz);
  r.accumulators = std::move(v.data.accumulators);
  return r;
}

void tidyRunFolder(const Restart& r) {
  for (const std::string& bad : r.refused) {
    std::error_code ec;
    fs::rename(bad, bad + ".refused", ec);
  }
  int removed = removeStaleTemporaries(r.runDir);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(r.runDir, ec))
    if (e.is_directory()) removed += removeStaleTemporaries(e.path().string());
  if (removed > 0)
    std::fprintf(stderr, "clogsim: removed %d temporary file%s left by the interrupted run\n", removed,
                 removed == 1 ? "" : "s");
}

}  // namespace clogsim
