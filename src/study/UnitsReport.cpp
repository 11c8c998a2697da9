#include "study/UnitsReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Files.h"

namespace clogsim::study {
namespace {

std::string significant(double v, int digits) {
  char buf[64];
  if (std::abs(v) < 1e6 && v == std::round(v)) {  // 1000, not 1e+03
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::vector<UnitsRow> unitsRows(const ExperimentInputs& in, const std::optional<TimeMapping>& mapping,
                                const RunLength& run) {
  const ExperimentScales s = computeScales(in);
  std::vector<UnitsRow> r = {
      {"flow_rate", "flow rate Q", in.flowRate * 60e9, "uL/min", "input"},
      {"slot_depth", "slot depth 2a", in.slotDepth * 1e6, "um", "input"},
      {"slot_width", "slot width 2b", in.slotWidth * 1e6, "um", "input"},
      {"capillary_length", "capillary length L", in.length * 1e3, "mm", "input"},
      {"colloid_radius", "colloid radius R", in.colloidRadius * 1e6, "um", "input"},
      {"viscosity", "viscosity eta", in.viscosity, "Pa s", "input"},
      {"temperature", "temperature T", in.temperature, "K", "input"},
      {"density", "density rho", in.density, "kg/m^3", "input"},
      {"volume", "capillary volume", s.volume * 1e9, "uL", "L 2a 2b"},
      {"mean_shear_rate", "mean shear rate gamma_av", s.meanShearRate, "1/s", "3Q/(8 a^2 b)"},
      {"residence_time", "residence time", s.residenceTime, "s", "volume/Q"},
      {"linear_velocity", "linear velocity v", s.linearVelocity, "m/s", "Q/(2a 2b)"},
      {"diffusion", "Stokes-Einstein D", s.diffusion, "m^2/s", "kT/(6 pi eta R)"},
      {"peclet", "Peclet number Pe", s.peclet, "", "v R/D"},
      {"reynolds", "particle Reynolds number Re", s.reynolds, "", "v R rho/eta"},
      {"diffusion_time", "diffusion time tau_D", s.diffusionTime, "s", "R^2/D"},
  };
  if (mapping) {
    const TimeMapping& m = *mapping;
    r.push_back({"D_sim", "simulated colloid D", m.dSim, "a0^2/t0", "input (" + m.source + ")"});
    r.push_back({"R_sim", "simulated colloid radius", m.rSim, "a0", "input"});
    r.push_back({"tau_D_sim", "simulated diffusion time", m.tauDSim, "t0", "R_sim^2/D_sim"});
    r.push_back({"seconds_per_time", "seconds per t0", m.secondsPerTime, "s/t0", "tau_D/tau_D_sim"});
    r.push_back({"dt_md", "MD time step", run.dtMd, "t0", "input"});
    r.push_back(
        {"seconds_per_md_step", "seconds per MD step", m.secondsPerStep(run.dtMd), "s", "dt_MD s/t0"});
    r.push_back({"run_steps", "run length", run.steps, "MD steps", "input"});
    r.push_back({"run_duration", "physical duration of the run", m.runHours(run.steps, run.dtMd), "h",
                 "steps dt_MD s/t0 / 3600"});
  }
  return r;
}

std::string formatText(const std::vector<UnitsRow>& rows) {
  std::size_t wq = 8, wv = 5;
  for (const UnitsRow& r : rows) {
    wq = std::max(wq, r.quantity.size());
    wv = std::max(wv, (significant(r.value, 3) + " " + r.unit).size());
  }
  std::ostringstream os;
  auto pad = [](const std::string& s, std::size_t w) {
    return s + std::string(w > s.size() ? w - s.size() : 0, ' ');
  };
  os << pad("quantity", wq) << "  " << pad("value", wv) << "  formula\n";
  for (const UnitsRow& r : rows) {
    std::string v = significant(r.value, 3);
    if (!r.unit.empty()) v += " " + r.unit;
    os << pad(r.quantity, wq) << "  " << pad(v, wv) << "  " << r.formula << "\n";
  }
  return os.str();
}

std::string formatCsv(const std::vector<UnitsRow>& rows) {
  std::ostringstream os;
  os << provenanceComment() << "# experiment scales (docs/MODEL.md section 2) and time mapping (docs/MODEL.md section 3)\n"
     << "key,quantity,value,unit,formula\n";
  for (const UnitsRow& r : rows)
    os << r.key << "," << csvCell(r.quantity) << "," << significant(r.value, 6) << "," << csvCell(r.unit)
       << "," << csvCell(r.formula) << "\n";
  return os.str();
}

std::string formatJson(const std::vector<UnitsRow>& rows) {
  std::ostringstream os;
  os << "{\n  \"program\": " << jsonString(versionString()) << ",\n  \"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const UnitsRow& r = rows[i];
    os << "    {\"key\": " << jsonString(r.key) << ", \"quantity\": " << jsonString(r.quantity)
       << ", \"value\": " << significant(r.value, 17) << ", \"unit\": " << jsonString(r.unit)
       << ", \"formula\": " << jsonString(r.formula) << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  os << "  ]\n}\n";
  return os.str();
}

}  // namespace clogsim::study
