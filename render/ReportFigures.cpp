#include "ReportFigures.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "HeadlessGL.h"
#include "ImageIO.h"
#include "LabelCanvas.h"
#include "RunFolder.h"
#include "core/Errors.h"
#include "core/Format.h"

namespace clogsim::render {
namespace {

std::size_t indexIn(const std::set<double>& values, double v) {
  return static_cast<std::size_t>(std::distance(values.begin(), values.find(v)));
}

const std::vector<double>& columnOf(const study::ReportRun& r, RunColumn c) {
  switch (c) {
    case RunColumn::KOverK0: return r.kOverK0;
    case RunColumn::Deposited: return r.deposited;
    case RunColumn::LargestCluster: return r.largestCluster;
  }
  return r.kOverK0;
}

bool plainWall(const study::ReportRun& r) { return r.discs == 0 || r.wall == "sticky"; }

constexpr std::array<unsigned char, 3> kKeyGrey{90, 90, 90};

// The corner of the chart the data leave emptiest: the share of each series'
// points inside a box of 40 % x 45 % of the data range at each corner, summed
// over the series (so a dense curve and a sparse log weigh alike); ties keep
// the earlier corner of `order`.
PlotSpec::Legend emptiestCorner(const PlotSpec& spec, const std::vector<PlotSpec::Legend>& order) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PlotSeries& s : spec.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]);
        x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]);
        y1 = std::max(y1, s.y[i]);
      }
  if (!(x1 > x0) || !(y1 > y0)) return order.front();
  PlotSpec::Legend best = order.front();
  double fewest = 1e300;
  for (PlotSpec::Legend c : order) {
    const bool left = c == PlotSpec::Legend::TopLeft || c == PlotSpec::Legend::BottomLeft;
    const bool top = c == PlotSpec::Legend::TopLeft || c == PlotSpec::Legend::TopRight;
    double share = 0.0;
    for (const PlotSeries& s : spec.series) {
      if (s.inLegend && s.x.size() <= 1) continue;  // a legend key, not data
      int inside = 0;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double u = (s.x[i] - x0) / (x1 - x0), v = (s.y[i] - y0) / (y1 - y0);
        if ((left ? u <= 0.4 : u >= 0.6) && (top ? v >= 0.55 : v <= 0.45)) ++inside;
      }
      share += s.x.empty() ? 0.0 : static_cast<double>(inside) / static_cast<double>(s.x.size());
    }
    if (share < fewest - 1e-12) {
      fewest = share;
      best = c;
    }
  }
  return best;
}

}  // namespace

PlotSpec studyPlot(const std::vector<study::ReportRun>& runs, RunColumn column, const study::ExperimentLog* log,
                   std::vector<std::string>* notes) {
  bool anyHours = false;
  for (const auto& r : runs) anyHours = anyHours || (r.rows() > 0 && r.timeUnit == "h");
  const std::string unit = anyHours ? "h" : "t0";
  const char* what = column == RunColumn::KOverK0     ? "k_over_k0"
                     : column == RunColumn::Deposited ? "deposited"
                                                      : "largest_cluster";
  std::vector<const study::ReportRun*> shown;
  for (const auto& r : runs) {
    if (r.rows() == 0) continue;
    if (r.timeUnit != unit) {
      if (notes) notes->push_back(r.name + ": not calibrated (time in t0), left out of the plots against hours");
      continue;
    }
    if (columnOf(r, column).size() != r.rows()) {
      if (notes) notes->push_back(r.name + ": timeseries.csv has no column " + what + ", left out of its plot");
      continue;
    }
    shown.push_back(&r);
  }
  if (shown.empty()) throw std::invalid_argument(std::string("no run has rows of ") + what + " to plot");

  // The key: colour = eps_cc, dashed = a wall other than sticky, width = Pe.
  std::set<double> eps, pe;
  std::set<std::string> walls;
  for (const auto* r : shown) {
    eps.insert(r->discs ? r->epsCC : -1.0);
    pe.insert(r->peclet > 0.0 ? r->peclet : r->bodyForce);
    walls.insert(r->discs ? r->wall : "no discs");
  }
  const bool byPeclet = shown.front()->peclet > 0.0;
  auto width = [&](const study::ReportRun& r) {
    const double steps = std::max<double>(1.0, static_cast<double>(pe.size()) - 1.0);
    return 1.5 + 3.0 * static_cast<double>(indexIn(pe, r.peclet > 0.0 ? r.peclet : r.bodyForce)) / steps;
  };
  PlotSpec spec;
  for (const auto* r : shown) {
    PlotSeries& s = spec.add(r->name, r->time, columnOf(*r, column),
                             plainWall(*r) ? PlotSeries::Style::Line : PlotSeries::Style::DashedLine);
    s.colour = paletteColour(indexIn(eps, r->discs ? r->epsCC : -1.0));
    s.lineWidth = pe.size() > 1 ? width(*r) : 2.5;
    s.inLegend = false;
  }
  // Legend entries only: one point each, on a point of the data (drawn as nothing).
  const double x0 = shown.front()->time.front(), y0 = columnOf(*shown.front(), column).front();
  auto key = [&](const std::string& label, std::array<unsigned char, 3> colour, PlotSeries::Style style,
                 double lineWidth) {
    PlotSeries& s = spec.add(label, {x0}, {y0}, style);
    s.colour = colour;
    s.lineWidth = lineWidth;
  };
  for (double e : eps)
    key(e < 0.0 ? "no discs" : "eps_cc " + printfNumber("%g", e) + " kT", paletteColour(indexIn(eps, e)),
        PlotSeries::Style::Line, 3.0);
  if (walls.size() > 1)
    for (const std::string& w : walls)
      key(w + (w == "no discs" ? "" : " walls"), kKeyGrey,
          w == "sticky" || w == "no discs" ? PlotSeries::Style::Line : PlotSeries::Style::DashedLine, 2.5);
  if (pe.size() > 1)
    for (double p : pe)
      key(byPeclet ? "Pe " + printfNumber("%g", p) : "g " + printfNumber("%.3g", p), kKeyGrey, PlotSeries::Style::Line,
          1.5 + 3.0 * static_cast<double>(indexIn(pe, p)) / (static_cast<double>(pe.size()) - 1.0));
  // What every run shares goes into the title.
  std::string shared;
  if (walls.size() == 1) shared += *walls.begin() + (*walls.begin() == "no discs" ? "" : " walls");
  if (pe.size() == 1)
    shared += (shared.empty() ? "" : ", ") +
              (byPeclet ? "Pe " + printfNumber("%g", *pe.begin()) : "g " + printfNumber("%.3g", *pe.begin()));

  spec.xTitle = unit == "h" ? "time (h)" : "time (t0)";
  switch (column) {
    case RunColumn::KOverK0:
      spec.title = "Conductivity k/k0 of every run";
      spec.yTitle = "k/k0";
      spec.legend = PlotSpec::Legend::BottomLeft;
      if (log) {
        if (unit != "h") {
          if (notes) notes->push_back("the laboratory log is not drawn: no run is calibrated to hours");
        } else {
          std::vector<double> h, k;
          for (std::size_t i = 0; i < log->size(); ++i) {
            h.push_back(log->time[i] / 3600.0);
            k.push_back(log->kOverK0[i]);
          }
          PlotSeries& s = spec.add("lab: " + std::filesystem::path(log->source).filename().string(), h, k,
                                   PlotSeries::Style::Points);
          s.colour = {60, 60, 60};
          s.markerSize = 5.0;
        }
      }
      break;
    case RunColumn::Deposited:
      spec.title = "Deposited discs of every run";
      spec.yTitle = "deposited discs";
      spec.legend = PlotSpec::Legend::TopLeft;
      break;
    case RunColumn::LargestCluster:
      spec.title = "Largest cluster of every run";
      spec.yTitle = "discs in the largest cluster";
      spec.legend = PlotSpec::Legend::TopLeft;
      break;
  }
  if (!shared.empty()) spec.title += " (" + shared + ")";
  using L = PlotSpec::Legend;
  spec.legend = emptiestCorner(spec, column == RunColumn::KOverK0 ? std::vector<L>{L::BottomLeft, L::TopRight, L::BottomRight, L::TopLeft}
                                                                 : std::vector<L>{L::TopLeft, L::BottomRight, L::TopRight, L::BottomLeft});
  return spec;
}

PlotSpec darcyPlot(const std::vector<study::DarcySet>& sets) {
  PlotSpec spec;
  spec.title = "Darcy curves: flux against pressure gradient";
  spec.xTitle = "log10 of dP/dy (kT/a0^3)";
  spec.yTitle = "log10 of flux (a0^2/t0)";
  spec.legend = PlotSpec::Legend::TopLeft;
  std::size_t k = 0;
  for (const study::DarcySet& s : sets) {
    if (!s.fit) continue;
    std::vector<double> x, y;
    for (const study::DarcyPoint& p : s.points) {
      x.push_back(std::log10(p.gradient));
      y.push_back(std::log10(p.flux));
    }
    const auto colour = paletteColour(k++);
    PlotSeries& pts = spec.add(s.label, x, y, PlotSeries::Style::Points);
    pts.colour = colour;
    // ln Q = a + b ln G, drawn over the set's gradients: log10 Q = a / ln 10 + b log10 G.
    const double x0 = *std::min_element(x.begin(), x.end()), x1 = *std::max_element(x.begin(), x.end());
    const double a = s.fit->intercept / std::log(10.0), b = s.fit->slope;
    PlotSeries& line = spec.add("slope " + printfNumber("%.3f", b) + " +- " + printfNumber("%.3f", s.fit->slopeError),
                                {x0, x1}, {a + b * x0, a + b * x1}, PlotSeries::Style::DashedLine);
    line.colour = colour;
  }
  if (spec.series.empty()) throw std::invalid_argument("no Darcy set has a fit to plot");
  using L = PlotSpec::Legend;
  spec.legend = emptiestCorner(spec, {L::TopLeft, L::BottomRight, L::TopRight, L::BottomLeft});
  return spec;
}

GridTile runGridTile(const study::ReportRun& r, bool withName) {
  GridTile t;
  t.label = withName || !r.hasConfig ? r.name + ": " + r.label() : r.label();
  // Without a box the tile keeps the study capillary's shape (75 x 450).
  t.lx = r.lx > 0.0 ? r.lx : 75.0;
  t.ly = r.ly > 0.0 ? r.ly : 450.0;
  if (!r.hasConfig) {
    t.label += "   (starting)";
    return t;
  }
  try {
    const RunInfo info = readRunInfo(r.dir);
    const std::vector<SeriesEntry> series = readSeries(r.dir, "colloids", "the run grid");
    t.discs = readDiscs(series.back().path, 0.5 * info.diameter);
    t.hasDiscs = true;
    t.label += "   " + timeLabel(series.back().time, info.secondsPerTime) + (r.finished ? "" : " (running)");
  } catch (const IoError&) {
    t.label += r.discs == 0 ? "   (no discs)" : "   (no saved colloid step yet)";
  }
  return t;
}

GridLayout runGridLayout(const std::vector<GridTile>& tiles, int width, int maxHeight) {
  if (tiles.empty()) throw std::invalid_argument("run grid: no tiles");
  double length = 0.0, across = 0.0;
  for (const GridTile& t : tiles) {
    length = std::max(length, t.ly);
    across = std::max(across, t.lx);
  }
  GridLayout g;
  g.width = width;
  g.gap = std::max(3, width / 200);
  g.titleHeight = std::max(24, width / 36);
  const int n = static_cast<int>(tiles.size());
  for (int cols = 1; cols <= n; ++cols) {
    const int rows = (n + cols - 1) / cols;
    const int tw = (width - g.gap * (cols + 1)) / cols;
    // micrograph() fits the window's length and 1.3 lx (glass on both sides) into the tile.
    const int th = static_cast<int>(std::ceil(1.3 * across * tw / length));
    const int h = g.titleHeight + rows * (th + g.gap) + g.gap;
    g = {cols, rows, tw, th, g.titleHeight, g.gap, width, h};
    if (h <= maxHeight || tw < 64) break;
  }
  return g;
}

vtkSmartPointer<vtkImageData> renderRunGrid(OffscreenContext& context, const std::vector<GridTile>& tiles,
                                            const GridLayout& lay, const std::string& title,
                                            const MicroscopeOptions& options) {
  if (tiles.empty()) throw std::invalid_argument("run grid: no tiles");
  const int w = context.width(), h = context.height();
  if (w != lay.width || h != lay.height)
    throw std::invalid_argument("run grid: the context is " + std::to_string(w) + "x" + std::to_string(h) +
                                ", the layout " + std::to_string(lay.width) + "x" + std::to_string(lay.height));
  auto image = filledImage(w, h, 30);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());

  std::vector<ImageLabel> labels;
  // One font for every tile label, small enough that the longest fits its tile
  // (Arial's mean advance is about 0.55 of the font size).
  std::size_t longest = 1;
  for (const GridTile& t : tiles) longest = std::max(longest, t.label.size());
  const int fits = static_cast<int>(0.92 * lay.tileWidth / (0.56 * static_cast<double>(longest)));
  const int font = std::max(8, std::min({lay.titleHeight * 2 / 3, std::max(10, lay.tileHeight / 7), fits}));
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const GridTile& t = tiles[i];
    const int col = static_cast<int>(i) % lay.columns, row = static_cast<int>(i) / lay.columns;
    const int x0 = lay.gap + col * (lay.tileWidth + lay.gap);
    const int yTop = h - lay.titleHeight - lay.gap - row * (lay.tileHeight + lay.gap);  // rows from the top
    const int y0 = yTop - lay.tileHeight;
    int fieldX0 = 0;
    if (t.hasDiscs) {
      MicroscopeOptions mo = options;
      mo.windowStart = 0.0;
      mo.windowLength = 0.0;
      mo.scaleBar = i + 1 == tiles.size();  // one bar, on the last tile
      const Micrograph m = micrograph(t.lx, t.ly, t.discs, mo, lay.tileWidth, lay.tileHeight);
      fieldX0 = m.fieldX0;
      const auto* src = static_cast<const unsigned char*>(m.image->GetScalarPointer());
      for (int py = 0; py < lay.tileHeight; ++py)
        std::copy(src + 3 * static_cast<std::size_t>(py) * lay.tileWidth,
                  src + 3 * static_cast<std::size_t>(py + 1) * lay.tileWidth,
                  out + 3 * (static_cast<std::size_t>(y0 + py) * w + x0));
      if (m.scaleBarUm > 0.0) {
        labels.push_back(scaleBarLabel(m, x0, y0, font));
      }
    } else {
      for (int py = 0; py < lay.tileHeight; ++py)
        std::fill(out + 3 * (static_cast<std::size_t>(y0 + py) * w + x0),
                  out + 3 * (static_cast<std::size_t>(y0 + py) * w + x0 + lay.tileWidth), 120);
    }
    ImageLabel l;
    l.text = t.label;
    l.x = x0 + fieldX0 + std::max(4, font / 3);
    l.y = yTop - std::max(3, font / 4);
    l.top = true;
    l.fontSize = font;
    l.colour = {0.05, 0.05, 0.05};
    l.backdrop = true;
    labels.push_back(l);
  }
  ImageLabel head;
  head.text = title;
  head.x = w / 2.0;
  head.align = ImageLabel::Align::Centre;
  head.y = h - std::max(3, lay.titleHeight / 8);
  head.top = true;
  head.fontSize = std::max(11, lay.titleHeight * 2 / 3);
  head.colour = {0.92, 0.92, 0.92};
  labels.push_back(head);
  LabelCanvas canvas(context);
  return canvas.render(image, labels);
}

}  // namespace clogsim::render
