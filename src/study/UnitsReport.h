#pragma once
// The table printed by `clogsim units`: the experiment's inputs and scales
// (docs/MODEL.md section 2) and, given a simulated colloid diffusion coefficient, the
// time mapping (docs/MODEL.md section 3). One row per quantity, in the units people
// quote them in (uL/min, um, s, hours), as text, CSV or JSON.
//
// Text: aligned columns "quantity  value unit  formula", values to 3
// significant figures. CSV: `key,quantity,value,unit,formula` with values to
// 6 significant figures, '#' comment lines on top. JSON: one object,
// {"rows": [{"key", "quantity", "value", "unit", "formula"}, ...]}.
#include <optional>
#include <string>
#include <vector>

#include "study/PhysicalUnits.h"

namespace clogsim::study {

struct UnitsRow {
  std::string key;       ///< machine name, e.g. "mean_shear_rate"
  std::string quantity;  ///< what people call it, e.g. "mean shear rate gamma_av"
  double value;          ///< in `unit`
  std::string unit;      ///< e.g. "1/s"
  std::string formula;   ///< how it is obtained, or "input"
};

/// The run-length side of the time mapping (docs/MODEL.md section 3 defaults).
struct RunLength {
  double dtMd = 0.01;  ///< MD time step, t0
  double steps = 1e7;  ///< MD steps of a run
};

/// Every row: the inputs, the scales and, when `mapping` is given, the mapping rows.
std::vector<UnitsRow> unitsRows(const ExperimentInputs& in, const std::optional<TimeMapping>& mapping,
                                const RunLength& run);

std::string formatText(const std::vector<UnitsRow>& rows);
std::string formatCsv(const std::vector<UnitsRow>& rows);
std::string formatJson(const std::vector<UnitsRow>& rows);

}  // namespace clogsim::study
