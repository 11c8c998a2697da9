#include "study/ExperimentLog.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/CsvTable.h"
#include "core/Files.h"

namespace clogsim::study {
namespace {

struct Quantity {
  const char* name;   // column prefix
  const char* label;  // for messages
  const char* units;  // the accepted spellings, for messages
};
constexpr Quantity kQuantities[] = {
    {"time", "time", "s, min, h"},
    {"dp", "pressure drop", "Pa, kPa, psi, bar"},
    {"q", "flow rate", "uL/min, uL/h, mL/min, mL/h, m^3/s"},
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "uL/min" -> "ul_min", "m^3/s" -> "m3_s".
std::string normaliseUnit(const std::string& unit) {
  std::string out;
  for (char c : lower(unit)) {
    if (c == '^' || c == ' ') continue;
    out += (c == '/') ? '_' : c;
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string at(const std::string& source, int line) {
  return "'" + source + "' line " + std::to_string(line) + ": ";
}

std::string format(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

double unitFactor(const std::string& quantity, const std::string& unit) {
  static const std::map<std::string, std::map<std::string, double>> factors = {
      {"time", {{"s", 1.0}, {"min", 60.0}, {"h", 3600.0}}},
      {"dp", {{"pa", 1.0}, {"kpa", 1e3}, {"psi", 6894.757293168361}, {"bar", 1e5}}},
      {"q",
       {{"ul_min", 1e-9 / 60.0},
        {"ul_h", 1e-9 / 3600.0},
        {"ml_min", 1e-6 / 60.0},
        {"ml_h", 1e-6 / 3600.0},
        {"m3_s", 1.0}}},
  };
  const auto q = factors.find(quantity);
  if (q == factors.end()) return 0.0;
  const auto u = q->second.find(normaliseUnit(unit));
  return u == q->second.end() ? 0.0 : u->second;
}

ExperimentLog ExperimentLog::read(const std::string& path, int baselineSamples) {
  if (!std::filesystem::is_regular_file(path))
    throw IoError("cannot read experiment log '" + path + "': no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read experiment log '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path, baselineSamples);
}

ExperimentLog ExperimentLog::parse(const std::string& text, const std::string& source, int baselineSamples) {
  if (baselineSamples < 1) throw IoError("the baseline of '" + source + "' needs at least 1 sample");
  const CsvTable t = CsvTable::parse(text, source);
  const int header = t.headerLine();

  // Units from a "# units: time=h, dp=psi, q=uL/min" comment, for bare column names.
  std::map<std::string, std::string> commentUnits;
  for (const std::string& c : t.comments()) {
    if (lower(c).rfind("units:", 0) != 0) continue;
    std::istringstream items(c.substr(6));
    std::string item;
    while (std::getline(items, item, ',')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos) continue;
      commentUnits[lower(trim(item.substr(0, eq)))] = trim(item.substr(eq + 1));
    }
  }

  // Which column holds each quantity, and its factor to SI.
  std::string column[3];
  double factor[3] = {0, 0, 0};
  for (const std::string& name : t.columnNames()) {
    const std::string n = lower(name);
    for (int k = 0; k < 3; ++k) {
      const std::string prefix = kQuantities[k].name;
      std::string unit;
      bool fromComment = false;
      if (n == prefix) {
        const auto u = commentUnits.find(prefix);
        if (u == commentUnits.end())
          throw IoError(at(source, header) + "column '" + name + "' has no unit: name it " + prefix +
                        "_<unit> or add '# units: " + prefix + "=<unit>' (" + kQuantities[k].label +
                        " units: " + kQuantities[k].units + ")");
        unit = u->second;
        fromComment = true;
      } else if (n.rfind(prefix + "_", 0) == 0) {
        unit = name.substr(prefix.size() + 1);
      } else {
        continue;
      }
      if (!column[k].empty())
        throw IoError(at(source, header) + "two " + kQuantities[k].label + " columns, '" + column[k] +
                      "' and '" + name + "'");
      factor[k] = unitFactor(prefix, unit);
      if (factor[k] == 0.0)
        throw IoError(at(source, header) + "unknown " + kQuantities[k].label + " unit '" + unit + "'" +
                      (fromComment ? " in the '# units:' line" : " in column '" + name + "'") +
                      " (known: " + kQuantities[k].units + ")");
      column[k] = name;
    }
  }
  std::string missing;
  for (int k = 0; k < 3; ++k)
    if (column[k].empty()) missing += std::string(missing.empty() ? "" : ", ") + kQuantities[k].label;
  if (!missing.empty())
    throw IoError(at(source, header) + "no " + missing +
                  " column (expected time_<unit>, dp_<unit>, q_<unit>, " + "e.g. time_h,dp_psi,q_ul_min)");
  if (t.rows() == 0)
    throw IoError("'" + source + "' has no samples (a header at line " + std::to_string(header) +
                  ", no rows)");
  if (static_cast<std::size_t>(baselineSamples) > t.rows())
    throw IoError("'" + source + "' has " + std::to_string(t.rows()) + " samples, fewer than the " +
                  std::to_string(baselineSamples) + " of the baseline");

  ExperimentLog log;
  log.source = source;
  log.baselineSamples = baselineSamples;
  log.comments = t.comments();
  const std::vector<double>& tc = t.column(column[0]);
  const std::vector<double>& pc = t.column(column[1]);
  const std::vector<double>& qc = t.column(column[2]);
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const int line = t.line(i);
    for (int k = 0; k < 3; ++k) {
      const double v = (k == 0 ? tc : k == 1 ? pc : qc)[i];
      if (!std::isfinite(v))
        throw IoError(at(source, line) + kQuantities[k].label + " '" + format(v) +
                      "' is not a finite number");
    }
    if (i > 0 && !(tc[i] > tc[i - 1]))
      throw IoError(at(source, line) + "time " + format(tc[i]) + " does not follow " + format(tc[i - 1]) +
                    " (line " + std::to_string(t.line(i - 1)) + "); times must increase");
    if (!(qc[i] > 0.0)) throw IoError(at(source, line) + "flow rate " + format(qc[i]) + " must be > 0");
    if (!(pc[i] > 0.0)) throw IoError(at(source, line) + "pressure drop " + format(pc[i]) + " must be > 0");
    log.time.push_back(tc[i] * factor[0]);
    log.pressureDrop.push_back(pc[i] * factor[1]);
    log.flowRate.push_back(qc[i] * factor[2]);
  }
  double r0 = 0.0;
  for (int i = 0; i < baselineSamples; ++i) r0 += log.pressureDrop[i] / log.flowRate[i];
  log.baselineResistance = r0 / baselineSamples;
  for (std::size_t i = 0; i < log.size(); ++i)
    log.kOverK0.push_back(log.baselineResistance / (log.pressureDrop[i] / log.flowRate[i]));
  return log;
}

}  // namespace clogsim::study
