#pragma once
// A laboratory log of a constant-flow-rate capillary experiment: time,
// pressure drop and flow rate, converted to SI, with the conductivity
//   k/k0 = (dP0/Q0) / (dP/Q)      (= dP0/dP at constant flow rate)
// where dP0/Q0 is the baseline resistance: the mean of dP/Q over the first
// `baselineSamples` samples (default 1: the first sample alone).
//
// File format (CSV as CsvTable reads it: '#' comment lines anywhere, one
// header line, rows of numbers; extra columns are ignored). Three columns,
// each named by quantity and unit, in either of two ways:
//   1. the unit in the column name:
//        time_h,dp_psi,q_ul_min
//   2. bare names with a units comment line above or below the header:
//        # units: time=h, dp=psi, q=uL/min
//        time,dp,q
// Units (case-insensitive; '/' may be written '_', "m^3" as "m3"):
//   time: s, min, h
//   dp (pressure drop): Pa, kPa, psi, bar
//   q (flow rate): uL/min, uL/h, mL/min, mL/h, m^3/s
// Checks, each an IoError naming the file and the line: a missing column or
// unit, an unknown unit, a value that is not a finite number, times that do
// not increase strictly, a flow rate or pressure drop <= 0, a log without
// samples, fewer samples than the baseline needs.
#include <string>
#include <vector>

namespace clogsim::study {

struct ExperimentLog {
  std::string source;                 ///< file name, for messages
  std::vector<double> time;           ///< s, as logged (converted from the file's unit)
  std::vector<double> pressureDrop;   ///< dP, Pa
  std::vector<double> flowRate;       ///< Q, m^3/s
  std::vector<double> kOverK0;        ///< (dP0/Q0) / (dP/Q)
  int baselineSamples = 1;            ///< samples averaged into dP0/Q0
  double baselineResistance = 0.0;    ///< dP0/Q0, Pa s/m^3
  std::vector<std::string> comments;  ///< the file's '#' lines (provenance)

  std::size_t size() const { return time.size(); }

  /// Reads and checks `path` (format above).
  static ExperimentLog read(const std::string& path, int baselineSamples = 1);
  /// The same from text in memory; `source` names it in errors.
  static ExperimentLog parse(const std::string& text, const std::string& source, int baselineSamples = 1);
};

/// SI factor of a unit of `quantity` ("time", "dp", "q"), or 0 when unknown.
double unitFactor(const std::string& quantity, const std::string& unit);

}  // namespace clogsim::study
