#pragma once
// Line and scatter plots drawn off-screen with VTK's charts (vtkChartXY in a
// vtkContextView), for figures of a run: a velocity profile against the
// analytic parabola, any time series against time, with curves from other
// files (an experiment's log) overlaid.
//
// A plot is described by plain data (PlotSpec) and drawn by renderPlot, so
// callers never see VTK and a spec can be built from any source and tested.
// Every series has its own x values: overlaid series need not share a grid.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace clogsim::render {

class OffscreenContext;

struct PlotSeries {
  enum class Style { Line, DashedLine, Points, LineAndPoints };
  std::string label;  ///< legend entry
  std::vector<double> x, y;
  Style style = Style::Line;
  std::array<unsigned char, 3> colour{0, 0, 0};
  double lineWidth = 2.5;   ///< pixels at 720 rows; scaled with the image height
  double markerSize = 9.0;  ///< pixels at 720 rows; scaled with the image height
  bool inLegend = true;     ///< false: drawn, but not listed in the legend
};

struct PlotSpec {
  std::string title;
  std::string xTitle;  ///< with the unit, e.g. "time (t0)"
  std::string yTitle;
  std::vector<PlotSeries> series;
  /// Where the legend goes; pick a corner the curves leave empty.
  enum class Legend { TopRight, BottomRight, TopLeft, BottomLeft, BottomCentre };
  Legend legend = Legend::TopRight;

  /// Adds a series with the next colour of a colour-blind-safe palette.
  PlotSeries& add(std::string label, std::vector<double> x, std::vector<double> y,
                  PlotSeries::Style style = PlotSeries::Style::Line);
};

/// The palette add() cycles through (Okabe & Ito), starting with blue.
std::array<unsigned char, 3> paletteColour(std::size_t index);

/// Draws `spec` into a new window on `context` (white background, the
/// context's size) and reads the picture back as RGB. Fonts scale with the
/// height so 1280 x 720 and 640 x 360 look alike. Throws std::invalid_argument
/// for a spec without series or with a series whose x and y differ in length.
vtkSmartPointer<vtkImageData> renderPlot(OffscreenContext& context, const PlotSpec& spec);

}  // namespace clogsim::render
