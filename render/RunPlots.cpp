#include "RunPlots.h"

#include <filesystem>
#include <sstream>

#include "io/OutputFiles.h"

namespace clogsim::render {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool matches(const std::string& pattern, const std::string& column) {
  if (!pattern.empty() && pattern[0] == '*') {
    const std::string suffix = pattern.substr(1);
    return column.size() >= suffix.size() && column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return pattern == column;
}

}  // namespace

std::string unitOf(const CsvTable& table, const std::string& column) {
  for (const std::string& comment : table.comments()) {
    std::istringstream groups(comment);
    std::string group;
    while (std::getline(groups, group, ';')) {
      const auto colon = group.find(':');
      if (colon == std::string::npos) continue;
      std::istringstream names(group.substr(0, colon));
      std::string name;
      while (std::getline(names, name, ',')) {
        if (matches(trim(name), column)) {
          std::string unit = trim(group.substr(colon + 1));
          // "a0 (strip centre)": keep the unit, drop the explanation.
          const auto paren = unit.find(" (");
          return paren == std::string::npos ? unit : unit.substr(0, paren);
        }
      }
    }
  }
  return "";
}

std::string axisTitle(const CsvTable& table, const std::string& column) {
  const std::string unit = unitOf(table, column);
  // Parentheses, not brackets: VTK's embedded Arial draws '[' as '(' anyway.
  return unit.empty() ? column : column + " (" + unit + ")";
}

PlotSpec profilePlot(const CsvTable& profile) {
  const std::vector<double>& x = profile.column("x");
  PlotSpec spec;
  spec.title = "Velocity profile across the capillary";
  spec.xTitle = "x, across the channel (" + (unitOf(profile, "x").empty() ? "a0" : unitOf(profile, "x")) + ")";
  const std::string vUnit = unitOf(profile, "vy");
  spec.yTitle = "v_y, along the channel (" + (vUnit.empty() ? "a0/t0" : vUnit) + ")";
  spec.legend = PlotSpec::Legend::BottomCentre;  // under the parabola's peak
  spec.add("analytic Poiseuille", x, profile.column("vy_analytic"), PlotSeries::Style::Line);
  spec.add("parabola fitted", x, profile.column("vy_fit"), PlotSeries::Style::DashedLine);
  spec.add("simulation", x, profile.column("vy"), PlotSeries::Style::Points);
  return spec;
}

PlotSpec seriesPlot(const CsvTable& table, const SeriesPlotOptions& options) {
  if (options.y.empty()) throw IoError("a series plot needs at least one y column");
  PlotSpec spec;
  const std::vector<double>& x = table.column(options.x);
  std::string names;
  for (const std::string& y : options.y) {
    const std::vector<double>& values = table.column(y);  // throws naming the column first
    spec.add(y, x, values, PlotSeries::Style::Line);
    names += (names.empty() ? "" : ", ") + y;
  }
  spec.title = options.title.empty() ? names + " against " + options.x : options.title;
  spec.xTitle = axisTitle(table, options.x);
  spec.legend = options.legend;
  // One unit on the axis when all columns share it; otherwise the names say it.
  const std::string unit = unitOf(table, options.y.front());
  bool shared = true;
  for (const std::string& y : options.y) shared = shared && unitOf(table, y) == unit;
  spec.yTitle = options.y.size() == 1 ? axisTitle(table, options.y.front())
                                      : (shared && !unit.empty() ? names + " (" + unit + ")" : names);
  return spec;
}

void addOverlay(PlotSpec& spec, const CsvTable& other, const std::string& xColumn, const std::string& yColumn,
                const std::string& label) {
  const std::string name =
      label.empty() ? std::filesystem::path(other.source()).filename().string() + ": " + yColumn : label;
  spec.add(name, other.column(xColumn), other.column(yColumn), PlotSeries::Style::Points);
}

}  // namespace clogsim::render
