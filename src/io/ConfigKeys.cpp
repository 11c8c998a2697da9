#include "io/ConfigKeys.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <sstream>
#include <utility>

#include "core/Errors.h"

namespace clogsim::config {
namespace {

// ---- strict value parsing and exact printing -------------------------------------

enum class Read { Ok, OutOfRange, NotANumber };

// The whole text as one finite double (an optional leading '+'); 1e400 is
// OutOfRange, "nan", "inf", "" and "5x" are NotANumber.
Read readDouble(const std::string& text, double& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (!text.empty() && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ptr != e || text.empty()) return Read::NotANumber;
  if (ec == std::errc::result_out_of_range) return Read::OutOfRange;
  return ec == std::errc{} && std::isfinite(v) ? Read::Ok : Read::NotANumber;
}

ConfigError outOfRange(const std::string& key, const std::string& text, const Range& r) {
  return ConfigError("'" + key + "' = " + text + " is out of range: it must " + r.requirement());
}

double parseDouble(const std::string& key, const std::string& text, const Range& range) {
  double v = 0.0;
  const Read r = readDouble(text, v);
  if (r == Read::OutOfRange) throw outOfRange(key, text, range);
  if (r != Read::Ok)
    throw ConfigError("'" + key + "' must be a number " + range.phrase() + ", got '" + text + "'");
  return v;
}

// Whole numbers (also written as 1e6). The value is range-checked as a double
// before any conversion to the field's type, so nothing wraps around.
double parseWhole(const std::string& key, const std::string& text, const Range& range) {
  double v = 0.0;
  const Read r = readDouble(text, v);
  if (r == Read::OutOfRange) throw outOfRange(key, text, range);
  if (r != Read::Ok || v != std::floor(v))
    throw ConfigError("'" + key + "' must be a whole number " + range.phrase() + ", got '" + text + "'");
  return v;
}

std::string formatDouble(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back exactly
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

std::string formatRangeEnd(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

void requireInRange(const std::string& key, double v, const Range& r, const std::string& text) {
  if (!r.contains(v)) throw outOfRange(key, text, r);
}

template <class E>
using Choices = std::vector<std::pair<std::string, E>>;

const Choices<XBoundary> kXBoundary{{"walls", XBoundary::Walls}, {"periodic", XBoundary::Periodic}};
const Choices<Thermostat> kThermostat{{"mbs", Thermostat::MaxwellBoltzmannScaling}, {"none", Thermostat::None}};
const Choices<WallFill> kWallFill{{"mirror", WallFill::Mirror}, {"rest", WallFill::Rest}};
const Choices<InitialVelocities> kInitVel{{"maxwell", InitialVelocities::Maxwell},
                                          {"equal_speed", InitialVelocities::EqualSpeed}};
const Choices<WallMode> kWallMode{{"sticky", WallMode::Sticky},
                                  {"sticky_sliding", WallMode::StickySliding},
                                  {"coated", WallMode::Coated},
                                  {"repulsive", WallMode::Repulsive}};
const Choices<K0Source> kK0Source{
    {"analytic", K0Source::Analytic}, {"reference", K0Source::Reference}, {"given", K0Source::Given}};
const Choices<InitialFlow> kInitialFlow{{"rest", InitialFlow::Rest}, {"poiseuille", InitialFlow::Poiseuille}};
const Choices<ProgressMode> kProgress{
    {"auto", ProgressMode::Auto}, {"always", ProgressMode::Always}, {"never", ProgressMode::Never}};
const Choices<FrameView> kFrameView{{"flow", FrameView::Flow}, {"microscope", FrameView::Microscope}};

// ---- key builders: a section struct of Config and one of its fields ----------------

template <class S, class T>
Key number(std::string name, S Config::*sec, T S::*field, std::string unit, Range range, std::string help) {
  Key k{name, Kind::Number, std::move(unit), std::move(help), range, {}, false, {}, {}, {}};
  k.set = [name, sec, field, range](Config& c, const std::string& text) {
    const double v = parseDouble(name, text, range);
    requireInRange(name, v, range, text);
    (c.*sec).*field = v;
  };
  k.get = [sec, field](const Config& c) { return formatDouble((c.*sec).*field); };
  k.value = [sec, field](const Config& c) { return static_cast<double>((c.*sec).*field); };
  return k;
}

template <class S, class T>
Key integer(std::string name, S Config::*sec, T S::*field, std::string unit, Range range, std::string help) {
  if (range.lo < static_cast<double>(std::numeric_limits<T>::lowest()) ||
      range.hi > static_cast<double>(std::numeric_limits<T>::max()) || range.hi > 9.0e15)
    throw std::logic_error("the range of " + name + " does not fit its field");  // the table itself is wrong
  Key k{name, Kind::Integer, std::move(unit), std::move(help), range, {}, false, {}, {}, {}};
  k.set = [name, sec, field, range](Config& c, const std::string& text) {
    const double v = parseWhole(name, text, range);
    requireInRange(name, v, range, text);  // before the cast: the ranges fit the field's type, nothing wraps
    (c.*sec).*field = static_cast<T>(v);
  };
  k.get = [sec, field](const Config& c) { return std::to_string((c.*sec).*field); };
  k.value = [sec, field](const Config& c) { return static_cast<double>((c.*sec).*field); };
  return k;
}

template <class S>
Key boolean(std::string name, bool S::*field, S Config::*sec, std::string help) {
  Key k{name, Kind::Bool, "", std::move(help), Range{0, 1}, {"true", "false"}, false, {}, {}, {}};
  k.set = [name, sec, field](Config& c, const std::string& text) {
    if (text != "true" && text != "false")
      throw ConfigError("'" + name + "' must be true or false, got '" + text + "'");
    (c.*sec).*field = text == "true";
  };
  k.get = [sec, field](const Config& c) { return std::string((c.*sec).*field ? "true" : "false"); };
  k.value = [sec, field](const Config& c) { return (c.*sec).*field ? 1.0 : 0.0; };
  return k;
}

template <class S, class E>
Key choice(std::string name, S Config::*sec, E S::*field, const Choices<E>& table, std::string help) {
  std::vector<std::string> names;
  for (const auto& entry : table) names.push_back(entry.first);
  Key k{name, Kind::Choice, "", std::move(help), Range{0, 0}, names, false, {}, {}, {}};
  k.set = [name, sec, field, &table](Config& c, const std::string& text) {
    for (const auto& [n, v] : table)
      if (n == text) {
        (c.*sec).*field = v;
        return;
      }
    std::string all;
    for (const auto& entry : table) all += (all.empty() ? "" : ", ") + entry.first;
    throw ConfigError("'" + name + "' must be one of " + all + ", got '" + text + "'");
  };
  k.get = [sec, field, &table](const Config& c) {
    for (const auto& [n, v] : table)
      if (v == (c.*sec).*field) return "\"" + n + "\"";
    return std::string("\"?\"");
  };
  k.value = [](const Config&) { return 0.0; };
  return k;
}

// run.decomposition: "auto", or "<ranks along y>x<ranks along z>" such as "4x2".
Key decompositionKey() {
  const std::string name = "run.decomposition";
  Key k{name, Kind::Text, "", "MPI layout: \"auto\", or ranks along y x ranks along z such as \"4x2\" (z only in the "
                              "3-D slot; their product is the number of ranks)",
        Range{0, 0}, {}, true, {}, {}, {}};
  k.set = [name](Config& c, const std::string& text) {
    if (text == "auto") {
      c.run.ranksY = c.run.ranksZ = 0;
      return;
    }
    const std::size_t x = text.find('x');
    auto whole = [&](const std::string& part, int& out) {
      if (part.empty() || part.size() > 4 || part.find_first_not_of("0123456789") != std::string::npos) return false;
      out = std::stoi(part);
      return out >= 1 && out <= 4096;
    };
    int y = 0, z = 0;
    if (x == std::string::npos || !whole(text.substr(0, x), y) || !whole(text.substr(x + 1), z))
      throw ConfigError("'" + name + "' must be \"auto\" or ranks along y x ranks along z such as \"4x2\" (1 to 4096 "
                        "each), got '" + text + "'");
    c.run.ranksY = y;
    c.run.ranksZ = z;
  };
  k.get = [](const Config& c) {
    return c.run.ranksY == 0 ? std::string("\"auto\"")
                             : "\"" + std::to_string(c.run.ranksY) + "x" + std::to_string(c.run.ranksZ) + "\"";
  };
  k.value = [](const Config&) { return 0.0; };
  return k;
}

Key restartable(Key k) {
  k.restartMayChange = true;
  return k;
}

constexpr double kHuge = 1e15;  // "no practical upper limit" for step counts and intervals

Range closed(double lo, double hi) { return {lo, hi, false, false}; }
Range aboveZero(double hi) { return {0.0, hi, true, false}; }
Range open(double lo, double hi) { return {lo, hi, true, true}; }

std::vector<Key> makeKeys() {
  using C = Config;
  return {
      integer("box.lx", &C::box, &Box::lx, "a0", closed(2, 100000), "cells across the capillary (x)"),
      integer("box.ly", &C::box, &Box::ly, "a0", closed(2, 1000000), "cells along the capillary (y, periodic)"),
      choice("box.x_boundary", &C::box, &Box::xBoundary, kXBoundary,
             "walls: no-slip walls at x = 0 and x = lx; periodic: bulk box"),
      integer("box.lz", &C::box, &Box::lz, "a0", closed(0, 100000),
              "cells through the depth (z) of the 3-D slot; 0: a 2-D run (3-D: clogsim run, with spheres by colloids.count, and bench srd)"),
      choice("box.z_boundary", &C::box, &Box::zBoundary, kXBoundary,
             "3-D only: walls: no-slip walls at z = 0 and z = lz; periodic"),
      number("solvent.density", &C::solvent, &SolventParams::density, "1/a0^2", aboveZero(1000),
             "M, mean SRD particles per cell"),
      number("solvent.kT", &C::solvent, &SolventParams::kT, "kT", aboveZero(1e6),
             "temperature of the solvent (and thermostat)"),
      number("solvent.mass", &C::solvent, &SolventParams::mass, "m", aboveZero(1e6), "mass of one SRD particle"),
      number("solvent.dt", &C::solvent, &SolventParams::dt, "t0", aboveZero(100), "collision interval dt_c"),
      number("solvent.alpha_deg", &C::solvent, &SolventParams::alphaDeg, "deg", open(0, 180),
             "SRD rotation angle"),
      number("solvent.body_force", &C::flow, &FlowParams::bodyForce, "a0/t0^2", closed(-100, 100),
             "g, acceleration along +y, dP/dy = rho g (one driving: this, flow.mean_velocity or flow.peclet)"),
      boolean("solvent.grid_shift", &SolventParams::gridShift, &C::solvent, "random grid shift every step"),
      boolean("solvent.virtual_wall_particles", &SolventParams::virtualWallParticles, &C::solvent,
              "top up wall-cut cells with virtual particles (no slip)"),
      choice("solvent.wall_fill", &C::solvent, &SolventParams::wallFill, kWallFill,
             "virtual particles move as the mirror image of the near-wall fluid, or rest"),
      integer("solvent.wall_mirror_rows", &C::solvent, &SolventParams::wallMirrorRows, "cells", closed(1, 10000),
              "rows on each side averaged for the mirror's reference velocity"),
      choice("solvent.thermostat", &C::solvent, &SolventParams::thermostat, kThermostat,
             "mbs: Maxwell-Boltzmann scaling per cell; none"),
      integer("solvent.thermostat_interval", &C::solvent, &SolventParams::thermostatInterval, "steps",
              closed(1, 1e9), "apply the thermostat every this many collisions"),
      choice("solvent.initial_velocities", &C::solvent, &SolventParams::initialVelocities, kInitVel,
             "maxwell: Maxwell-Boltzmann at kT; equal_speed: all at sqrt(2kT/m)"),
      integer("solvent.sort_interval", &C::solvent, &SolventParams::sortInterval, "steps", closed(0, 1e9),
              "re-sort particles by cell every this many steps (0 = never)"),
      boolean("solvent.exact_sums", &SolventParams::exactSums, &C::solvent,
              "cell sums in fixed point: the same bits in any particle order (forced on by MPI runs)"),
      restartable(integer("run.steps", &C::run, &RunParams::steps, "steps", closed(0, kHuge),
                          "SRD collision steps to run")),
      integer("run.seed", &C::run, &RunParams::seed, "", closed(0, 9e15), "seed of every random number"),
      restartable(integer("run.threads", &C::run, &RunParams::threads, "", closed(0, 4096),
                          "OpenMP threads (0 = OMP_NUM_THREADS or all cores)")),
      integer("run.warmup", &C::run, &RunParams::warmup, "steps", closed(0, kHuge),
              "steps before the velocity profile is averaged (below run.steps)"),
      decompositionKey(),
      restartable(choice("run.progress", &C::run, &RunParams::progress, kProgress,
                         "progress on stderr: auto (only on a terminal), always, never")),
      boolean("run.stop_when_settled", &RunParams::stopWhenSettled, &C::run,
              "stop before run.steps once every disc is deposited and k/k0 is steady over run.settle_window, "
              "or a blockage has held over it"),
      integer("run.settle_window", &C::run, &RunParams::settleWindow, "steps", closed(1, kHuge),
              "window over which a settled run must hold (whole time-series rows)"),
      number("run.settle_tolerance", &C::run, &RunParams::settleTolerance, "", open(0, 1),
             "largest change of the window mean of k/k0 from the window before that counts as steady"),
      integer("output.interval", &C::output, &OutputParams::interval, "steps", closed(1, kHuge),
              "steps between time-series rows"),
      integer("output.sample_interval", &C::output, &OutputParams::sampleInterval, "steps", closed(1, kHuge),
              "steps between samples of the velocity profile"),
      integer("output.profile_bins", &C::output, &OutputParams::profileBins, "", closed(0, 100000),
              "bins across the channel (0 = one per cell column)"),
      integer("output.vtk_interval", &C::output, &OutputParams::vtkInterval, "steps", closed(0, kHuge),
              "steps between solvent-field .vti files, averaged over the interval (0 = off)"),
      integer("output.field_sample_interval", &C::output, &OutputParams::fieldSampleInterval, "steps",
              closed(1, kHuge), "steps between the samples averaged into each .vti file"),
      restartable(integer("output.checkpoint_interval", &C::output, &OutputParams::checkpointInterval, "steps",
                          closed(0, kHuge),
                          "steps between HDF5 checkpoints, the last two kept (0 = only at the end and on a "
                          "signal)")),
      number("output.seconds_per_time", &C::output, &OutputParams::secondsPerTime, "s/t0", closed(0, 1e12),
             "physical seconds per time unit t0, for PhysicalTime in VTK files (0 = not calibrated)"),
      restartable(integer("output.frame_interval", &C::output, &OutputParams::frameInterval, "steps",
                          closed(0, kHuge),
                          "steps between PNG frames frames_<view>/frame_<step>.png rendered during the run (0 = "
                          "off; needs a build with rendering)")),
      restartable(choice("output.frame_view", &C::output, &OutputParams::frameView, kFrameView,
                         "view of the in-run frames: microscope (brightfield micrograph) or flow (speed map + "
                         "discs)")),
      restartable(integer("output.catalyst_interval", &C::output, &OutputParams::catalystInterval, "steps",
                          closed(1, kHuge),
                          "steps between calls of the clogsim run --catalyst scripts, whose own triggers then "
                          "choose their steps; the fields channel averages the samples since the previous call")),
      number("colloids.area_fraction", &C::colloids, &ColloidParams::areaFraction, "", closed(0, 0.9),
             "disc area / box area (0 and count = 0: no colloids; the study uses 0.04)"),
      integer("colloids.count", &C::colloids, &ColloidParams::count, "", closed(0, 1e7),
              "exact number of discs (> 0 overrides area_fraction; with the insertion gap they may cover at most "
              "45 % of the box); in a 3-D slot the number of spheres (at most 30 % of the volume)"),
      number("colloids.diameter", &C::colloids, &ColloidParams::diameter, "a0", closed(0.5, 1000),
             "sigma_cc, disc diameter (at least half a cell: smaller discs are not resolved by the solvent)"),
      number("colloids.mass", &C::colloids, &ColloidParams::mass, "m", closed(0, 1e9),
             "disc mass M (0 = displaced fluid, rho pi sigma^2/4; else at least 0.001)"),
      number("colloids.eps_cc", &C::colloids, &ColloidParams::epsCC, "kT", aboveZero(1e4),
             "depth of the double-Yukawa pair well"),
      number("colloids.well_gap", &C::colloids, &ColloidParams::wellGap, "a0", aboveZero(100),
             "r_m - sigma: the well minimum beyond contact"),
      number("colloids.k_repulsive", &C::colloids, &ColloidParams::kRepulsive, "1/a0", aboveZero(1000),
             "k_R, screening of the repulsive Yukawa"),
      number("colloids.k_attractive", &C::colloids, &ColloidParams::kAttractive, "1/a0", aboveZero(1000),
             "k_A, screening of the attractive Yukawa (< k_R)"),
      number("colloids.cutoff", &C::colloids, &ColloidParams::cutoff, "a0", aboveZero(1000),
             "pair cut-off: potential and force shifted to 0 there (beyond diameter + well_gap, below half the "
             "periodic box)"),
      number("colloids.eps_cs", &C::colloids, &ColloidParams::epsCS, "kT", aboveZero(1e4),
             "eps_cs of the 48-24 colloid-solvent repulsion"),
      number("colloids.sigma_cs", &C::colloids, &ColloidParams::sigmaCS, "a0", aboveZero(100),
             "s of the 48-24 colloid-solvent repulsion (the discs' solvent exclusion may cover at most half the "
             "box)"),
      integer("colloids.md_steps", &C::colloids, &ColloidParams::mdSteps, "", closed(1, 10000),
              "N_MD, MD steps per collision (dt_MD = dt_c/N_MD)"),
      integer("colloids.pair_substeps", &C::colloids, &ColloidParams::pairSubsteps, "", closed(1, 1000),
              "inner steps of the stiff colloid pair and wall forces per MD step (r-RESPA)"),
      choice("colloids.wall", &C::colloids, &ColloidParams::wall, kWallMode,
             "sticky: immobilised on contact; sticky_sliding: bound on contact, free to slide along the wall; "
             "coated: mirror-image well; repulsive"),
      integer("colloids.coverage_segments", &C::colloids, &ColloidParams::coverageSegments, "", closed(1, 1e7),
              "segments along y for the wall coverage (at most 10 per cell)"),
      number("colloids.insert_gap", &C::colloids, &ColloidParams::insertGap, "a0", closed(0, 100),
             "minimum surface gap at insertion, between discs and to the walls"),
      number("colloids.external_force", &C::colloids, &ColloidParams::externalForce, "kT/a0", closed(-1000, 1000),
             "constant force on every disc along +y (0 = none; e.g. a mobility measurement)"),
      number("flow.mean_velocity", &C::flow, &FlowParams::meanVelocity, "a0/t0", closed(-100, 100),
             "drive by the clean-slit mean velocity v; g = 12 nu v / W^2 (0 = not stated)"),
      number("flow.peclet", &C::flow, &FlowParams::peclet, "", closed(-1e9, 1e9),
             "drive by the flow Peclet number Pe = v R / D (0 = not stated)"),
      number("flow.colloid_diffusion", &C::flow, &FlowParams::colloidDiffusion, "a0^2/t0", closed(0, 1e6),
             "D of one colloid in the capillary, for Pe (measure it: clogsim calibrate)"),
      choice("flow.initial_profile", &C::flow, &FlowParams::initialFlow, kInitialFlow,
             "solvent at rest, or on the analytic Poiseuille profile of the driving (3-D: the duct's series solution)"),
      choice("flow.k0", &C::flow, &FlowParams::k0, kK0Source,
             "k0 of k/k0: analytic clean slit, a clean reference run first, or given"),
      number("flow.k0_value", &C::flow, &FlowParams::k0Value, "a0/t0", closed(0, 1e6),
             "clean-channel mean velocity when flow.k0 = given"),
      integer("flow.k0_steps", &C::flow, &FlowParams::k0Steps, "steps", closed(0, kHuge),
              "averaged steps of the reference run (0 = 6 slowest-mode lifetimes)"),
  };
}

}  // namespace

std::string Range::text() const {
  return std::string(loOpen ? "(" : "[") + formatRangeEnd(lo) + ", " + formatRangeEnd(hi) + (hiOpen ? ")" : "]");
}

std::string Range::phrase() const {
  if (hi >= kHuge) return std::string(loOpen ? "> " : ">= ") + formatRangeEnd(lo);
  return "in " + text();
}

std::string Range::requirement() const { return (hi >= kHuge ? "be " : "lie ") + phrase(); }

void Key::check(const Config& c) const {
  if (kind != Kind::Number && kind != Kind::Integer) return;
  const double v = value(c);
  if (!std::isfinite(v) || !range.contains(v)) requireInRange(name, v, range, get(c));
}

const std::vector<Key>& keys() {
  static const std::vector<Key> table = makeKeys();
  return table;
}

const Key& findKey(const std::string& name) {
  for (const Key& k : keys())
    if (k.name == name) return k;
  const std::string section = name.substr(0, name.find('.'));
  std::string known;
  for (const Key& k : keys())
    if (k.section() == section) known += (known.empty() ? "" : ", ") + k.name;
  throw ConfigError("unknown config key '" + name + "'" +
                    (known.empty() ? std::string(" (sections: box, solvent, run, output, colloids, flow)")
                                   : " (known in [" + section + "]: " + known + ")"));
}

namespace {
std::string allowed(const Key& k) {
  switch (k.kind) {
    case Kind::Number:
    case Kind::Integer: return k.range.text();
    case Kind::Bool: return "true, false";
    case Kind::Choice: {
      std::string s;
      for (const std::string& c : k.choices) s += (s.empty() ? "" : ", ") + c;
      return s;
    }
    case Kind::Text: return "text (see its description)";
  }
  return "";
}
}  // namespace

std::vector<std::string> describeKeys() {
  std::vector<std::string> lines;
  const Config defaults;
  for (const Key& k : keys()) {
    std::string line = k.name;
    line.resize(std::max<std::size_t>(line.size() + 1, 34), ' ');
    std::string unit = k.unit.empty() ? "" : "[" + k.unit + "]";
    unit.resize(std::max<std::size_t>(unit.size() + 1, 11), ' ');
    lines.push_back(line + unit + k.help + "; " + allowed(k) + " (default " + k.get(defaults) +
                    (k.restartMayChange ? "; a restart may change it" : "") + ")");
  }
  return lines;
}

std::string keysMarkdown() {
  std::ostringstream os;
  const Config defaults;
  os << "| key | unit | allowed | default | meaning |\n|---|---|---|---|---|\n";
  for (const Key& k : keys()) {
    std::string def = k.get(defaults);
    def.erase(std::remove(def.begin(), def.end(), '"'), def.end());
    os << "| `" << k.name << "` | " << k.unit << " | " << allowed(k) << " | " << def << " | " << k.help
       << (k.restartMayChange ? " (a restart may change it)" : "") << " |\n";
  }
  return os.str();
}

std::string restartKeysText() {
  std::vector<std::string> names;
  for (const Key& k : keys())
    if (k.restartMayChange) names.push_back(k.name);
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == names.size() ? " and " : ", ")) + names[i];
  return s;
}

}  // namespace clogsim::config
