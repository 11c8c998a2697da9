#include "io/Config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace clogsim {
namespace {

// ---- strict value parsing ------------------------------------------------------

double parseDouble(const std::string& key, const std::string& text) {
  double v = 0.0;
  const char* b = text.data();
  const char* e = b + text.size();
  if (!text.empty() && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc{} || ptr != e || !std::isfinite(v))
    throw ConfigError("'" + key + "' must be a number, got '" + text + "'");
  return v;
}

std::int64_t parseInteger(const std::string& key, const std::string& text) {
  const double v = parseDouble(key, text);  // accepts 1e6 as well as 1000000
  if (v != std::floor(v) || std::fabs(v) > 9.0e15)
    throw ConfigError("'" + key + "' must be a whole number, got '" + text + "'");
  return static_cast<std::int64_t>(v);
}

bool parseBool(const std::string& key, const std::string& text) {
  if (text == "true") return true;
  if (text == "false") return false;
  throw ConfigError("'" + key + "' must be true or false, got '" + text + "'");
}

template <class E>
E parseChoice(const std::string& key, const std::string& text,
              const std::vector<std::pair<std::string, E>>& choices) {
  std::string names;
  for (const auto& [name, value] : choices) {
    if (name == text) return value;
    names += (names.empty() ? "" : ", ") + name;
  }
  throw ConfigError("'" + key + "' must be one of " + names + ", got '" + text + "'");
}

template <class E>
std::string choiceName(E value, const std::vector<std::pair<std::string, E>>& choices) {
  for (const auto& [name, v] : choices)
    if (v == value) return name;
  return "?";
}

std::string formatDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

const std::vector<std::pair<std::string, XBoundary>> kXBoundary{{"walls", XBoundary::Walls},
                                                                 {"periodic", XBoundary::Periodic}};
const std::vector<std::pair<std::string, Thermostat>> kThermostat{
    {"mbs", Thermostat::MaxwellBoltzmannScaling}, {"none", Thermostat::None}};
const std::vector<std::pair<std::string, WallFill>> kWallFill{{"mirror", WallFill::Mirror},
                                                              {"rest", WallFill::Rest}};
const std::vector<std::pair<std::string, InitialVelocities>> kInitVel{
    {"maxwell", InitialVelocities::Maxwell}, {"equal_speed", InitialVelocities::EqualSpeed}};
const std::vector<std::pair<std::string, WallMode>> kWallMode{
    {"sticky", WallMode::Sticky},
    {"sticky_sliding", WallMode::StickySliding},
    {"coated", WallMode::Coated},
    {"repulsive", WallMode::Repulsive}};
const std::vector<std::pair<std::string, K0Source>> kK0Source{
    {"analytic", K0Source::Analytic}, {"reference", K0Source::Reference}, {"given", K0Source::Given}};
const std::vector<std::pair<std::string, InitialFlow>> kInitialFlow{{"rest", InitialFlow::Rest},
                                                                    {"poiseuille", InitialFlow::Poiseuille}};
const std::vector<std::pair<std::string, ProgressMode>> kProgress{
    {"auto", ProgressMode::Auto}, {"always", ProgressMode::Always}, {"never", ProgressMode::Never}};

const std::vector<std::pair<std::string, FrameView>> kFrameView{{"flow", FrameView::Flow},
                                                                {"microscope", FrameView::Microscope}};

// ---- the key table: the one place that lists every parameter ---------------------

enum class Kind { Number, Integer, Bool, Choice };

struct Key {
  std::string name;  // section.key
  Kind kind;
  std::string unit;
  std::string help;
  std::function<void(Config&, const std::string&)> set;
  std::function<std::string(const Config&)> get;
};

#define CLOGSIM_NUMBER(NAME, FIELD, UNIT, HELP)                                                 \
  Key {                                                                                        \
    NAME, Kind::Number, UNIT, HELP,                                                            \
        [](Config& c, const std::string& v) { c.FIELD = parseDouble(NAME, v); },               \
        [](const Config& c) { return formatDouble(c.FIELD); }                                  \
  }
#define CLOGSIM_INTEGER(NAME, FIELD, UNIT, HELP)                                                \
  Key {                                                                                        \
    NAME, Kind::Integer, UNIT, HELP,                                                           \
        [](Config& c, const std::string& v) {                                                  \
          c.FIELD = static_cast<decltype(c.FIELD)>(parseInteger(NAME, v));                     \
        },                                                                                     \
        [](const Config& c) { return std::to_string(c.FIELD); }                                \
  }
#define CLOGSIM_BOOL(NAME, FIELD, HELP)                                                          \
  Key {                                                                                        \
    NAME, Kind::Bool, "", HELP, [](Config& c, const std::string& v) { c.FIELD = parseBool(NAME, v); }, \
        [](const Config& c) { return std::string(c.FIELD ? "true" : "false"); }               \
  }
#define CLOGSIM_CHOICE(NAME, FIELD, TABLE, HELP)                                                 \
  Key {                                                                                        \
    NAME, Kind::Choice, "", HELP,                                                              \
        [](Config& c, const std::string& v) { c.FIELD = parseChoice(NAME, v, TABLE); },        \
        [](const Config& c) { return "\"" + choiceName(c.FIELD, TABLE) + "\""; }               \
  }

const std::vector<Key>& keys() {
  static const std::vector<Key> table{
      CLOGSIM_INTEGER("box.lx", box.lx, "a0", "cells across the capillary (x)"),
      CLOGSIM_INTEGER("box.ly", box.ly, "a0", "cells along the capillary (y, periodic)"),
      CLOGSIM_CHOICE("box.x_boundary", box.xBoundary, kXBoundary,
                     "walls: no-slip walls at x = 0 and x = lx; periodic: bulk box"),
      CLOGSIM_NUMBER("solvent.density", solvent.density, "1/a0^2", "M, mean SRD particles per cell"),
      CLOGSIM_NUMBER("solvent.kT", solvent.kT, "kT", "temperature of the solvent (and thermostat)"),
      CLOGSIM_NUMBER("solvent.mass", solvent.mass, "m", "mass of one SRD particle"),
      CLOGSIM_NUMBER("solvent.dt", solvent.dt, "t0", "collision interval dt_c"),
      CLOGSIM_NUMBER("solvent.alpha_deg", solvent.alphaDeg, "deg", "SRD rotation angle, in (0, 180)"),
      // The stated body force; one of the three drivings (solvent/FlowDriving.h).
      Key{"solvent.body_force", Kind::Number, "a0/t0^2",
          "g, acceleration along +y, dP/dy = rho g (one driving: this, flow.mean_velocity or flow.peclet)",
          [](Config& c, const std::string& v) {
            c.flow.statedBodyForce = parseDouble("solvent.body_force", v);
            c.solvent.bodyForce = c.flow.statedBodyForce;
          },
          [](const Config& c) {
            return formatDouble(c.flow.derivedActive ? c.flow.statedBodyForce : c.solvent.bodyForce);
          }},
      CLOGSIM_BOOL("solvent.grid_shift", solvent.gridShift, "random grid shift every step"),
      CLOGSIM_BOOL("solvent.virtual_wall_particles", solvent.virtualWallParticles,
                   "top up wall-cut cells with virtual particles (no slip)"),
      CLOGSIM_CHOICE("solvent.wall_fill", solvent.wallFill, kWallFill,
                     "virtual particles move as the mirror image of the near-wall fluid, or rest"),
      CLOGSIM_INTEGER("solvent.wall_mirror_rows", solvent.wallMirrorRows, "cells",
                      "rows on each side averaged for the mirror's reference velocity"),
      CLOGSIM_CHOICE("solvent.thermostat", solvent.thermostat, kThermostat,
                     "mbs: Maxwell-Boltzmann scaling per cell; none"),
      CLOGSIM_INTEGER("solvent.thermostat_interval", solvent.thermostatInterval, "steps",
                      "apply the thermostat every this many collisions"),
      CLOGSIM_CHOICE("solvent.initial_velocities", solvent.initialVelocities, kInitVel,
                     "maxwell: Maxwell-Boltzmann at kT; equal_speed: all at sqrt(2kT/m)"),
      CLOGSIM_INTEGER("solvent.sort_interval", solvent.sortInterval, "steps",
                      "re-sort particles by cell every this many steps (0 = never)"),
      CLOGSIM_INTEGER("run.steps", run.steps, "steps", "SRD collision steps to run"),
      CLOGSIM_INTEGER("run.seed", run.seed, "", "seed of every random number"),
      CLOGSIM_INTEGER("run.threads", run.threads, "", "OpenMP threads (0 = OMP_NUM_THREADS or all cores)"),
      CLOGSIM_INTEGER("run.warmup", run.warmup, "steps", "steps before the velocity profile is averaged"),
      CLOGSIM_CHOICE("run.progress", run.progress, kProgress,
                     "progress on stderr: auto (only on a terminal), always, never"),
      CLOGSIM_BOOL("run.stop_when_settled", run.stopWhenSettled,
                   "stop before run.steps once every disc is deposited and k/k0 is steady over run.settle_window, "
                   "or a blockage has held over it"),
      CLOGSIM_INTEGER("run.settle_window", run.settleWindow, "steps",
                      "window over which a settled run must hold (whole time-series rows)"),
      CLOGSIM_NUMBER("run.settle_tolerance", run.settleTolerance, "",
                     "largest change of the window mean of k/k0 from the window before that counts as steady"),
      CLOGSIM_INTEGER("output.interval", output.interval, "steps", "steps between time-series rows"),
      CLOGSIM_INTEGER("output.sample_interval", output.sampleInterval, "steps",
                      "steps between samples of the velocity profile"),
      CLOGSIM_INTEGER("output.profile_bins", output.profileBins, "",
                      "bins across the channel (0 = one per cell column)"),
      CLOGSIM_NUMBER("colloids.area_fraction", colloids.areaFraction, "",
                     "disc area / box area (0 and count = 0: no colloids; the study uses 0.04)"),
      CLOGSIM_INTEGER("colloids.count", colloids.count, "", "exact number of discs (> 0 overrides area_fraction)"),
      CLOGSIM_NUMBER("colloids.diameter", colloids.diameter, "a0", "sigma_cc, disc diameter"),
      CLOGSIM_NUMBER("colloids.mass", colloids.mass, "m", "disc mass M (0 = displaced fluid, rho pi sigma^2/4)"),
      CLOGSIM_NUMBER("colloids.eps_cc", colloids.epsCC, "kT", "depth of the double-Yukawa pair well"),
      CLOGSIM_NUMBER("colloids.well_gap", colloids.wellGap, "a0", "r_m - sigma: the well minimum beyond contact"),
      CLOGSIM_NUMBER("colloids.k_repulsive", colloids.kRepulsive, "1/a0", "k_R, screening of the repulsive Yukawa"),
      CLOGSIM_NUMBER("colloids.k_attractive", colloids.kAttractive, "1/a0",
                     "k_A, screening of the attractive Yukawa (< k_R)"),
      CLOGSIM_NUMBER("colloids.cutoff", colloids.cutoff, "a0", "pair cut-off, potential shifted to 0 there"),
      CLOGSIM_NUMBER("colloids.eps_cs", colloids.epsCS, "kT", "eps_cs of the 48-24 colloid-solvent repulsion"),
      CLOGSIM_NUMBER("colloids.sigma_cs", colloids.sigmaCS, "a0", "s of the 48-24 colloid-solvent repulsion"),
      CLOGSIM_INTEGER("colloids.md_steps", colloids.mdSteps, "", "N_MD, MD steps per collision (dt_MD = dt_c/N_MD)"),
      CLOGSIM_INTEGER("colloids.pair_substeps", colloids.pairSubsteps, "",
                      "inner steps of the stiff colloid pair and wall forces per MD step (r-RESPA)"),
      CLOGSIM_CHOICE("colloids.wall", colloids.wall, kWallMode,
                     "sticky: immobilised on contact; sticky_sliding: bound on contact, free to slide along the "
                     "wall; coated: mirror-image well; repulsive"),
      CLOGSIM_INTEGER("colloids.coverage_segments", colloids.coverageSegments, "",
                      "segments along y for the wall coverage"),
      CLOGSIM_NUMBER("colloids.insert_gap", colloids.insertGap, "a0",
                     "minimum surface gap at insertion, between discs and to the walls"),
      CLOGSIM_NUMBER("colloids.external_force", colloids.externalForce, "kT/a0",
                     "constant force on every disc along +y (0 = none; e.g. a mobility measurement)"),
      // ---- VTK fields and HDF5 checkpoints (issue 6) ----
      CLOGSIM_INTEGER("output.vtk_interval", output.vtkInterval, "steps",
                      "steps between solvent-field .vti files, averaged over the interval (0 = off)"),
      CLOGSIM_INTEGER("output.field_sample_interval", output.fieldSampleInterval, "steps",
                      "steps between the samples averaged into each .vti file"),
      CLOGSIM_INTEGER("output.checkpoint_interval", output.checkpointInterval, "steps",
                      "steps between HDF5 checkpoints, the last two kept (0 = only at the end and on a signal)"),
      CLOGSIM_NUMBER("output.seconds_per_time", output.secondsPerTime, "s/t0",
                     "physical seconds per time unit t0, for PhysicalTime in VTK files (0 = not calibrated)"),
      // ---- frames rendered during the run (issue 5) ----
      CLOGSIM_INTEGER("output.frame_interval", output.frameInterval, "steps",
                      "steps between PNG frames frames_<view>/frame_<step>.png rendered during the run (0 = off; "
                      "needs a build with rendering)"),
      CLOGSIM_CHOICE("output.frame_view", output.frameView, kFrameView,
                     "view of the in-run frames: microscope (brightfield micrograph) or flow (speed map + discs)"),
      // ---- driving and k/k0 (issue 4) ----
      CLOGSIM_NUMBER("flow.mean_velocity", flow.meanVelocity, "a0/t0",
                     "drive by the clean-slit mean velocity v; g = 12 nu v / W^2 (0 = not stated)"),
      CLOGSIM_NUMBER("flow.peclet", flow.peclet, "",
                     "drive by the flow Peclet number Pe = v R / D (0 = not stated)"),
      CLOGSIM_NUMBER("flow.colloid_diffusion", flow.colloidDiffusion, "a0^2/t0",
                     "D of one colloid in the capillary, for Pe (measure it: clogsim calibrate)"),
      CLOGSIM_CHOICE("flow.initial_profile", flow.initialFlow, kInitialFlow,
                     "solvent at rest, or on the analytic Poiseuille profile of the driving"),
      CLOGSIM_CHOICE("flow.k0", flow.k0, kK0Source,
                     "k0 of k/k0: analytic clean slit, a clean reference run first, or given"),
      CLOGSIM_NUMBER("flow.k0_value", flow.k0Value, "a0/t0", "clean-channel mean velocity when flow.k0 = given"),
      CLOGSIM_INTEGER("flow.k0_steps", flow.k0Steps, "steps",
                      "averaged steps of the reference run (0 = 6 slowest-mode lifetimes)"),
  };
  return table;
}

#undef CLOGSIM_NUMBER
#undef CLOGSIM_INTEGER
#undef CLOGSIM_BOOL
#undef CLOGSIM_CHOICE

const Key& findKey(const std::string& name) {
  for (const Key& k : keys())
    if (k.name == name) return k;
  const std::string section = name.substr(0, name.find('.'));
  std::string known;
  for (const Key& k : keys())
    if (k.name.rfind(section + ".", 0) == 0) known += (known.empty() ? "" : ", ") + k.name;
  throw ConfigError("unknown config key '" + name + "'" +
                    (known.empty() ? std::string(" (sections: box, solvent, run, output, colloids, flow)")
                                   : " (known in [" + section + "]: " + known + ")"));
}

std::string nodeText(const toml::node& n, const std::string& key) {
  if (auto v = n.as_string()) return v->get();
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_floating_point()) return formatDouble(v->get());
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  throw ConfigError("'" + key + "' must be a single value, not a table or array");
}

// Applies every key of a parsed TOML table to c (the file and the checkpoint text share this).
void applyTable(Config& c, const toml::table& root, const std::string& path) {
  for (const auto& [section, node] : root) {
    const std::string sec(section.str());
    const toml::table* t = node.as_table();
    if (!t) throw ConfigError("config file '" + path + "': '" + sec + "' must be a [section]");
    for (const auto& [name, value] : *t) {
      const std::string key = sec + "." + std::string(name.str());
      try {
        findKey(key).set(c, nodeText(value, key));
      } catch (const ConfigError& e) {
        throw ConfigError("config file '" + path + "' line " +
                          std::to_string(value.source().begin.line) + ": " + e.what());
      }
    }
  }
}

}  // namespace

void Config::loadFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError("config file '" + path + "' does not exist");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "config file '" << path << "' line " << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
  applyTable(*this, root, path);
  applyDriving();
}

void Config::loadText(const std::string& text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "config file '" << origin << "' line " << e.source().begin.line << ": " << e.description();
    throw ConfigError(os.str());
  }
  applyTable(*this, root, origin);
  applyDriving();
}

void Config::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set expects section.key=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
  findKey(key).set(*this, value);
  applyDriving();
}

DrivingReport Config::driving() const {
  DrivingInputs in;
  in.statedBodyForce = flow.statedBodyForce;
  in.meanVelocity = flow.meanVelocity;
  in.peclet = flow.peclet;
  in.colloidDiffusion = flow.colloidDiffusion;
  in.colloidRadius = 0.5 * colloids.diameter;
  in.width = box.lx;
  try {
    return resolveDriving(solvent, in);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

void Config::applyDriving() {
  if (flow.meanVelocity != 0.0 || flow.peclet != 0.0) {
    try {
      const DrivingReport r = driving();
      if (std::isfinite(r.bodyForce)) solvent.bodyForce = r.bodyForce;
      flow.derivedActive = true;
    } catch (const ConfigError&) {
      // two drivings at once: validate() says so
    }
  } else if (flow.derivedActive) {
    solvent.bodyForce = flow.statedBodyForce;
    flow.derivedActive = false;
  }
}

std::size_t Config::solventParticleCount() const {
  return static_cast<std::size_t>(std::llround(solvent.density * box.area()));
}

void Config::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError(what);
  };
  require(box.lx >= 2, "box.lx = " + std::to_string(box.lx) + ": the box needs at least 2 cells across");
  require(box.ly >= 2, "box.ly = " + std::to_string(box.ly) + ": the box needs at least 2 cells along y");
  require(box.area() <= 4.0e8, "box.lx * box.ly is too large (at most 4e8 cells)");
  require(solvent.density > 0.0, "solvent.density = " + formatDouble(solvent.density) + ": must be > 0");
  require(solvent.kT > 0.0, "solvent.kT must be > 0");
  require(solvent.mass > 0.0, "solvent.mass must be > 0");
  require(solvent.dt > 0.0, "solvent.dt = " + formatDouble(solvent.dt) + ": the collision interval must be > 0");
  require(solvent.alphaDeg > 0.0 && solvent.alphaDeg < 180.0,
          "solvent.alpha_deg = " + formatDouble(solvent.alphaDeg) + ": must lie in (0, 180) degrees");
  require(solvent.sortInterval >= 0, "solvent.sort_interval must be >= 0");
  require(solvent.wallMirrorRows >= 1, "solvent.wall_mirror_rows must be >= 1");
  require(solvent.thermostatInterval >= 1, "solvent.thermostat_interval must be >= 1 step");
  const double n = solvent.density * box.area();
  require(n >= 1.0, "solvent.density * box area gives no particle at all");
  require(n < 4.0e9, "too many solvent particles (at most 4e9)");
  require(run.steps >= 0, "run.steps must be >= 0");
  require(run.threads >= 0, "run.threads must be >= 0 (0 = automatic)");
  require(run.warmup >= 0, "run.warmup must be >= 0");
  require(output.interval >= 1, "output.interval must be >= 1 step");
  require(run.settleWindow >= output.interval,
          "run.settle_window = " + std::to_string(run.settleWindow) + " must hold at least one time-series row " +
              "(output.interval = " + std::to_string(output.interval) + ")");
  require(run.settleTolerance > 0.0 && run.settleTolerance < 1.0, "run.settle_tolerance must lie in (0, 1)");
  require(!run.stopWhenSettled || colloids.enabled(),
          "run.stop_when_settled needs colloids (it waits for them to deposit): set colloids.area_fraction or "
          "colloids.count, or drop it");
  require(output.sampleInterval >= 1, "output.sample_interval must be >= 1 step");
  require(output.profileBins >= 0 && output.profileBins <= 100000, "output.profile_bins must be in [0, 100000]");
  // ---- VTK fields and HDF5 checkpoints (issue 6) ----
  require(output.vtkInterval >= 0, "output.vtk_interval must be >= 0 (0 = off)");
  require(output.fieldSampleInterval >= 1, "output.field_sample_interval must be >= 1 step");
  require(output.vtkInterval == 0 || output.vtkInterval % output.fieldSampleInterval == 0,
          "output.vtk_interval = " + std::to_string(output.vtkInterval) +
              " must be a multiple of output.field_sample_interval = " + std::to_string(output.fieldSampleInterval) +
              " (every field file averages the same number of samples)");
  require(output.checkpointInterval >= 0, "output.checkpoint_interval must be >= 0 (0 = only at the end)");
  // Frames need not fall on VTK steps: they are rendered from the live state.
  require(output.frameInterval >= 0, "output.frame_interval must be >= 0 (0 = off)");
  require(output.secondsPerTime >= 0.0, "output.seconds_per_time must be >= 0 (0 = not calibrated)");
  // ---- driving and k/k0 (issue 4)
  const DrivingReport drive = driving();  // throws on two drivings at once
  require(!(drive.stated == Driving::Peclet && flow.colloidDiffusion <= 0.0),
          "flow.peclet needs the colloid diffusion coefficient flow.colloid_diffusion (a0^2/t0; measure it with "
          "clogsim calibrate)");
  require(flow.colloidDiffusion >= 0.0, "flow.colloid_diffusion must be >= 0");
  require(!(drive.stated != Driving::BodyForce && drive.stated != Driving::None && !box.walls()),
          "flow.mean_velocity and flow.peclet need walls (box.x_boundary = \"walls\"): the slit relations "
          "define them");
  require(std::isfinite(drive.bodyForce) && drive.mach < 1.0,
          "the driving gives a centre-line velocity of " + formatDouble(std::round(drive.maxVelocity * 1e3) / 1e3) +
              " a0/t0, Mach " + formatDouble(std::round(drive.mach * 1e3) / 1e3) +
              ": the flow would be supersonic for the SRD gas (lower the driving; below Mach 0.3 it is nearly "
              "incompressible)");
  require(flow.initialFlow == InitialFlow::Rest || box.walls(),
          "flow.initial_profile = \"poiseuille\" needs walls (box.x_boundary = \"walls\")");
  require(flow.k0 != K0Source::Given || flow.k0Value > 0.0, "flow.k0 = \"given\" needs flow.k0_value > 0");
  require(flow.k0Value >= 0.0, "flow.k0_value must be >= 0");
  require(flow.k0Steps >= 0, "flow.k0_steps must be >= 0 (0 = automatic)");
  require(flow.k0 != K0Source::Reference || (box.walls() && solvent.bodyForce != 0.0),
          "flow.k0 = \"reference\" needs walls and a driving (k0 is the clean channel's flow)");
  // Streaming assumes a particle never crosses the whole channel in one step.
  const double vmax = 10.0 * std::sqrt(solvent.kT / solvent.mass) + std::fabs(solvent.bodyForce) * solvent.dt;
  require(vmax * solvent.dt < box.lx,
          "solvent.dt is too long for the box: a thermal particle would cross it in one step");
  // ---- colloids
  const ColloidParams& c = colloids;
  require(c.areaFraction >= 0.0, "colloids.area_fraction must be >= 0");
  require(c.count >= 0, "colloids.count must be >= 0");
  if (!c.enabled()) return;
  require(c.diameter > 0.0, "colloids.diameter must be > 0");
  require(c.mass >= 0.0, "colloids.mass must be >= 0 (0 = matched to the displaced fluid)");
  require(c.epsCC > 0.0, "colloids.eps_cc must be > 0 kT");
  require(c.epsCS > 0.0, "colloids.eps_cs must be > 0 kT");
  require(c.sigmaCS > 0.0, "colloids.sigma_cs must be > 0");
  require(c.mdSteps >= 1 && c.mdSteps <= 10000, "colloids.md_steps must be in [1, 10000]");
  require(c.pairSubsteps >= 1 && c.pairSubsteps <= 1000, "colloids.pair_substeps must be in [1, 1000]");
  require(c.coverageSegments >= 1 && c.coverageSegments <= box.ly * 10,
          "colloids.coverage_segments must be in [1, 10 box.ly]");
  require(c.insertGap >= 0.0, "colloids.insert_gap must be >= 0");
  const double span = box.walls() ? c.diameter + 2.0 * c.insertGap : c.diameter;
  require(span < box.lx && c.diameter < box.ly,
          "colloids.diameter = " + formatDouble(c.diameter) + " does not fit in the channel (box.lx = " +
              std::to_string(box.lx) + ", box.ly = " + std::to_string(box.ly) +
              (box.walls() ? ", with colloids.insert_gap to each wall" : "") + ")");
  require(box.ly >= 3, "colloids need box.ly >= 3");
  require(c.cutoff > c.diameter + c.wellGap,
          "colloids.cutoff = " + formatDouble(c.cutoff) + " must lie beyond the well at colloids.diameter + colloids.well_gap");
  const DoubleYukawa pair = makePairPotential();  // throws if the shape has no minimum
  (void)pair;
  // Random sequential insertion jams near 0.547 in 2-D; with the gap, refuse early what cannot work.
  const double reff = 0.5 * c.diameter + 0.5 * c.insertGap;
  const double fill = static_cast<double>(colloidCount()) * std::numbers::pi * reff * reff /
                      ((box.walls() ? box.lx - 2.0 * c.insertGap : box.lx) * static_cast<double>(box.ly));
  require(fill <= 0.45, (c.count > 0 ? "colloids.count = " + std::to_string(c.count)
                                      : "colloids.area_fraction = " + formatDouble(c.areaFraction) + " (" +
                                            std::to_string(colloidCount()) + " discs)") +
                            " is too high to insert at random without overlap: discs with the "
                            "insertion gap would cover " + formatDouble(std::round(fill * 1000) / 10) +
                            " % of the box (at most 45 %)");
  require(std::fabs(solvent.bodyForce) * solvent.dt * solvent.dt < 1.0,
          "solvent.body_force is too large for the colloid coupling (g dt_c^2 / 2 must stay below 0.5 a0)");
}

std::size_t Config::colloidCount() const {
  if (colloids.count > 0) return static_cast<std::size_t>(colloids.count);
  const double r = 0.5 * colloids.diameter;
  return static_cast<std::size_t>(std::llround(colloids.areaFraction * box.area() / (std::numbers::pi * r * r)));
}

double Config::colloidMass() const {
  if (colloids.mass > 0.0) return colloids.mass;
  const double r = 0.5 * colloids.diameter;
  return solvent.density * solvent.mass * std::numbers::pi * r * r;
}

DoubleYukawa Config::makePairPotential() const {
  const ColloidParams& c = colloids;
  try {
    return DoubleYukawa(c.diameter, c.diameter + c.wellGap, c.kRepulsive, c.kAttractive, c.cutoff, c.epsCC);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("colloids.k_repulsive = " + formatDouble(c.kRepulsive) + ", colloids.k_attractive = " +
                      formatDouble(c.kAttractive) + ", colloids.well_gap = " + formatDouble(c.wellGap) + ": " +
                      e.what());
  }
}

std::string Config::toToml() const {
  // One [section] each, in the order sections first appear in the key table
  // (a section's keys need not be adjacent there).
  std::vector<std::string> sections;
  for (const Key& k : keys()) {
    const std::string sec = k.name.substr(0, k.name.find('.'));
    if (std::find(sections.begin(), sections.end(), sec) == sections.end()) sections.push_back(sec);
  }
  std::ostringstream os;
  for (const std::string& sec : sections) {
    os << (&sec == &sections.front() ? "" : "\n") << "[" << sec << "]\n";
    for (const Key& k : keys()) {
      if (k.name.compare(0, sec.size() + 1, sec + ".") != 0) continue;
      os << k.name.substr(sec.size() + 1) << " = " << k.get(*this);
      if (!k.unit.empty()) os << "  # " << k.unit;
      os << "\n";
    }
    if (sec == "flow")
      os << "# resolved: body force g = " << formatDouble(solvent.bodyForce)
         << " a0/t0^2 (from the one driving stated; solvent/FlowDriving.h)\n";
  }
  return os.str();
}

std::vector<std::string> Config::describeKeys() {
  std::vector<std::string> lines;
  const Config defaults;
  for (const Key& k : keys()) {
    std::string line = k.name;
    line.resize(std::max<std::size_t>(line.size() + 1, 34), ' ');
    std::string unit = k.unit.empty() ? "" : "[" + k.unit + "]";
    unit.resize(std::max<std::size_t>(unit.size() + 1, 11), ' ');
    lines.push_back(line + unit + k.help + " (default " + k.get(defaults) + ")");
  }
  return lines;
}

}  // namespace clogsim
