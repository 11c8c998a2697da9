#pragma once
// The plots of a run folder, as PlotSpecs built from its CSV files:
//   profile.csv    -> the measured v_y(x) against the fitted and the analytic
//                     Poiseuille parabola;
//   timeseries.csv -> any column(s) against time (or another column), with
//                     optional overlays from other CSV files (an experiment).
// Axis titles carry the units read from the files' '#' unit comments
// ("# time: t0; mean_vx, mean_vy: a0/t0"), so a new column with a documented
// unit needs no code here.
#include <string>
#include <vector>

#include "LinePlot.h"
#include "core/CsvTable.h"

namespace clogsim::render {

/// The unit of `column` from comments of the form "a, b: unit; c: unit"
/// ('*_fit' matches any column ending in _fit), or "" when none is given.
std::string unitOf(const CsvTable& table, const std::string& column);

/// "name (unit)", or the bare name when the unit is unknown.
std::string axisTitle(const CsvTable& table, const std::string& column);

/// Velocity profile from a profile.csv table (columns x, vy, vy_fit, vy_analytic).
PlotSpec profilePlot(const CsvTable& profile);

struct SeriesPlotOptions {
  std::string x = "time";          ///< column on the horizontal axis
  std::vector<std::string> y;      ///< columns on the vertical axis (at least one)
  std::string title;               ///< default: "<y...> against <x>"
  PlotSpec::Legend legend = PlotSpec::Legend::BottomRight;  ///< suits series that rise and level off
};

/// Columns of a timeseries.csv-like table against one of its columns.
/// Throws IoError naming a missing column.
PlotSpec seriesPlot(const CsvTable& table, const SeriesPlotOptions& options);

/// Adds `yColumn` against `xColumn` of another table (e.g. an experiment's
/// log) to `spec` as points, labelled `label` (default: "<file>: <column>").
void addOverlay(PlotSpec& spec, const CsvTable& other, const std::string& xColumn, const std::string& yColumn,
                const std::string& label = "");

}  // namespace clogsim::render
