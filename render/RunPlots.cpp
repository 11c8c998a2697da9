#include "RunPlots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/Files.h"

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

// profile.csv gives the analytic and the fitted parabola only at the strip
// centres, which draws a coarse channel as a polygon. Both are exact
// quadratics, so the least-squares quadratic through them reproduces them and
// can be drawn on a fine grid. A column that is not a parabola (residual above
// 1e-5 of its range: CSVs round to 6 digits or more) is drawn as it is.
void smoothParabola(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& fx,
                    std::vector<double>& fy) {
  fx = x;
  fy = y;
  if (x.size() < 3) return;
  // Normal equations of y = c0 + c1 x + c2 x^2, solved by Cramer's rule
  // (x is shifted to its mean to keep them well conditioned).
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double S[5] = {0, 0, 0, 0, 0}, T[3] = {0, 0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double u = x[i] - mean;
    double p = 1.0;
    for (int k = 0; k < 5; ++k, p *= u) {
      S[k] += p;
      if (k < 3) T[k] += p * y[i];
    }
  }
  auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double h, double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double D = det3(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
  if (D == 0.0) return;
  const double c0 = det3(T[0], S[1], S[2], T[1], S[2], S[3], T[2], S[3], S[4]) / D;
  const double c1 = det3(S[0], T[0], S[2], S[1], T[1], S[3], S[2], T[2], S[4]) / D;
  const double c2 = det3(S[0], S[1], T[0], S[1], S[2], T[1], S[2], S[3], T[2]) / D;
  auto q = [&](double v) { return c0 + (c1 + c2 * (v - mean)) * (v - mean); };
  double lo = y[0], hi = y[0], worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    lo = std::min(lo, y[i]);
    hi = std::max(hi, y[i]);
    worst = std::max(worst, std::abs(q(x[i]) - y[i]));
  }
  if (worst > 1e-5 * std::max(hi - lo, 1e-300)) return;
  constexpr int kSamples = 200;
  fx.resize(kSamples);
  fy.resize(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    fx[k] = x.front() + (x.back() - x.front()) * k / (kSamples - 1.0);
    fy[k] = q(fx[k]);
  }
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
  std::vector<double> fx, fy;
  smoothParabola(x, profile.column("vy_analytic"), fx, fy);
  spec.add("analytic Poiseuille", fx, fy, PlotSeries::Style::Line);
  smoothParabola(x, profile.column("vy_fit"), fx, fy);
  spec.add("parabola fitted", fx, fy, PlotSeries::Style::DashedLine);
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
