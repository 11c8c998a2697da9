#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "study/PhysicalUnits.h"

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Units.h"
#include "sim/Config.h"
#include "core/Files.h"

namespace clogsim::study {
namespace {

void requirePositive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0)) throw ConfigError(std::string(what) + " must be a finite number > 0");
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  std::string s = os.str();
  // TOML floats need a '.' or an exponent; "nan" is TOML's own spelling.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A TOML basic string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += (c == '\n') ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace

void ExperimentInputs::validate() const {
  requirePositive(flowRate, "flow rate Q");
  requirePositive(slotDepth, "slot depth");
  requirePositive(slotWidth, "slot width");
  requirePositive(length, "capillary length");
  requirePositive(colloidRadius, "colloid radius R");
  requirePositive(viscosity, "viscosity eta");
  requirePositive(temperature, "temperature T");
  requirePositive(density, "density rho");
}

ExperimentScales computeScales(const ExperimentInputs& in) {
  in.validate();
  ExperimentScales s{};
  s.halfDepth = in.slotDepth / 2.0;
  s.halfWidth = in.slotWidth / 2.0;
  s.area = in.slotDepth * in.slotWidth;
  s.volume = s.area * in.length;
  s.meanShearRate = 3.0 * in.flowRate / (8.0 * s.halfDepth * s.halfDepth * s.halfWidth);
  s.residenceTime = s.volume / in.flowRate;
  s.linearVelocity = in.flowRate / s.area;
  s.diffusion = kBoltzmann * in.temperature / (6.0 * units::pi * in.viscosity * in.colloidRadius);
  s.peclet = s.linearVelocity * in.colloidRadius / s.diffusion;
  s.reynolds = s.linearVelocity * in.colloidRadius * in.density / in.viscosity;
  s.diffusionTime = in.colloidRadius * in.colloidRadius / s.diffusion;
  return s;
}

TimeMapping TimeMapping::fromDiffusion(double dSim, double rSim, double tauDSeconds, std::string source) {
  requirePositive(dSim, "the colloid diffusion coefficient D_sim");
  requirePositive(rSim, "the colloid radius R_sim");
  requirePositive(tauDSeconds, "the physical diffusion time tau_D");
  TimeMapping m;
  m.dSim = dSim;
  m.rSim = rSim;
  m.tauDSim = rSim * rSim / dSim;
  m.tauDSeconds = tauDSeconds;
  m.secondsPerTime = tauDSeconds / m.tauDSim;
  m.source = std::move(source);
  return m;
}

std::string TimeMapping::toToml(const std::string& header) const {
  std::ostringstream os;
  os << header;
  if (!header.empty() && header.back() != '\n') os << '\n';
  os << "# clogsim time mapping (docs/MODEL.md section 3): tau_D_sim = R_sim^2 / D_sim matched to tau_D_s\n"
     << "seconds_per_time = " << number(secondsPerTime) << "  # s per t0\n"
     << "tau_D_sim = " << number(tauDSim) << "  # t0\n"
     << "D_sim = " << number(dSim) << "  # a0^2/t0\n"
     << "R_sim = " << number(rSim) << "  # a0\n"
     << "tau_D_s = " << number(tauDSeconds) << "  # s\n"
     << "source = " << quoted(source) << "\n";
  return os.str();
}

TimeMapping TimeMapping::parseToml(const std::string& text, const std::string& sourceName) {
  toml::table t;
  try {
    t = toml::parse(text, sourceName);
  } catch (const toml::parse_error& e) {
    throw IoError("'" + sourceName + "' line " + std::to_string(e.source().begin.line) + ": " +
                  std::string(e.description()));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto numberKey = [&](const char* key, bool required) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) throw IoError("'" + sourceName + "' has no '" + key + "' (s per t0)");
      return nan;
    }
    if (!n->is_number()) throw IoError("'" + sourceName + "': '" + key + "' must be a number");
    return n->value<double>().value_or(nan);
  };
  TimeMapping m;
  m.secondsPerTime = numberKey("seconds_per_time", true);
  if (!(std::isfinite(m.secondsPerTime) && m.secondsPerTime > 0.0))
    throw IoError("'" + sourceName + "': seconds_per_time must be a finite number > 0");
  m.tauDSim = numberKey("tau_D_sim", false);
  m.dSim = numberKey("D_sim", false);
  m.rSim = numberKey("R_sim", false);
  m.tauDSeconds = numberKey("tau_D_s", false);
  if (const toml::node* n = t.get("source")) {
    if (!n->is_string()) throw IoError("'" + sourceName + "': 'source' must be a string");
    m.source = n->value<std::string>().value_or("");
  }
  if (std::isfinite(m.tauDSim) && std::isfinite(m.tauDSeconds) && m.tauDSim > 0.0) {
    const double expected = m.tauDSeconds / m.tauDSim;
    if (std::abs(expected / m.secondsPerTime - 1.0) > 1e-6)
      throw IoError("'" + sourceName + "': seconds_per_time = " + number(m.secondsPerTime) +
                    " disagrees with tau_D_s / tau_D_sim = " + number(expected));
  }
  return m;
}

TimeMapping TimeMapping::readFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw IoError("cannot read '" + path + "': no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parseToml(text.str(), path);
}

void TimeMapping::writeFile(const std::string& path) const {
  writeFileAtomic(path, toToml(provenanceComment()));
}

}  // namespace clogsim::study
