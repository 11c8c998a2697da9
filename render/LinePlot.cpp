#include "LinePlot.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <stdexcept>

#include "ChartStyle.h"
#include "HeadlessGL.h"
#include "ImageIO.h"

namespace clogsim::render {

std::array<unsigned char, 3> paletteColour(std::size_t index) {
  // Okabe & Ito's colour-blind-safe set, without its yellow (unreadable on white).
  static const std::array<std::array<unsigned char, 3>, 7> kPalette{{
      {0, 114, 178},    // blue
      {213, 94, 0},     // vermillion
      {0, 158, 115},    // bluish green
      {204, 121, 167},  // reddish purple
      {230, 159, 0},    // orange
      {86, 180, 233},   // sky blue
      {0, 0, 0},        // black
  }};
  return kPalette[index % kPalette.size()];
}

PlotSeries& PlotSpec::add(std::string label, std::vector<double> x, std::vector<double> y,
                          PlotSeries::Style style) {
  PlotSeries s;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = style;
  s.colour = paletteColour(series.size());
  series.push_back(std::move(s));
  return series.back();
}

namespace {

void styleAxis(vtkAxis* axis, const std::string& title, double scale) {
  styleChartAxis(axis, title, scale, 22, 18);
  axis->GetGridPen()->SetColor(220, 220, 220);
}

vtkSmartPointer<vtkTable> seriesTable(const PlotSeries& s) {
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("x");
  y->SetName(s.label.empty() ? "y" : s.label.c_str());
  x->SetNumberOfValues(static_cast<vtkIdType>(s.x.size()));
  y->SetNumberOfValues(static_cast<vtkIdType>(s.y.size()));
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    x->SetValue(static_cast<vtkIdType>(i), s.x[i]);
    y->SetValue(static_cast<vtkIdType>(i), s.y[i]);
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(x);
  table->AddColumn(y);
  return table;
}

}  // namespace

vtkSmartPointer<vtkImageData> renderPlot(OffscreenContext& context, const PlotSpec& spec) {
  if (spec.series.empty()) throw std::invalid_argument("plot '" + spec.title + "' has no series");
  for (const PlotSeries& s : spec.series) {
    if (s.x.size() != s.y.size() || s.x.empty()) {
      throw std::invalid_argument("plot series '" + s.label + "' has " + std::to_string(s.x.size()) +
                                  " x and " + std::to_string(s.y.size()) + " y values");
    }
  }
  // Sizes are chosen for 720 rows; a floor keeps small test images legible.
  const double scale = std::max(0.8, context.height() / 720.0);
  auto window = makeRenderWindow(context);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(window);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.title);
  styleChartText(chart->GetTitleProperties(), static_cast<int>(26 * scale), true);
  styleAxis(chart->GetAxis(vtkAxis::BOTTOM), spec.xTitle, scale);
  styleAxis(chart->GetAxis(vtkAxis::LEFT), spec.yTitle, scale);
  chart->SetShowLegend(true);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetLabelSize(static_cast<int>(18 * scale));
  using L = PlotSpec::Legend;
  const L corner = spec.legend;
  legend->SetHorizontalAlignment(corner == L::TopLeft || corner == L::BottomLeft ? vtkChartLegend::LEFT
                                 : corner == L::BottomCentre                     ? vtkChartLegend::CENTER
                                                                                 : vtkChartLegend::RIGHT);
  legend->SetVerticalAlignment(corner == L::TopRight || corner == L::TopLeft ? vtkChartLegend::TOP
                                                                             : vtkChartLegend::BOTTOM);
  legend->GetBrush()->SetColor(255, 255, 255, 230);

  // The tables must live until the chart is drawn; the plots hold references.
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (const PlotSeries& s : spec.series) {
    tables.push_back(seriesTable(s));
    const bool points = s.style == PlotSeries::Style::Points;
    vtkPlot* plot = chart->AddPlot(points ? vtkChart::POINTS : vtkChart::LINE);
    plot->SetInputData(tables.back(), 0, 1);
    plot->SetLabel(s.label);
    plot->SetLegendVisibility(s.inLegend);
    plot->SetColor(s.colour[0], s.colour[1], s.colour[2], 255);
    plot->SetWidth(static_cast<float>(s.lineWidth * scale));
    if (s.style == PlotSeries::Style::DashedLine) plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    auto* marked = vtkPlotPoints::SafeDownCast(plot);
    if (marked) {
      const bool withMarkers = points || s.style == PlotSeries::Style::LineAndPoints;
      marked->SetMarkerStyle(withMarkers ? vtkPlotPoints::CIRCLE : vtkPlotPoints::NONE);
      marked->SetMarkerSize(static_cast<float>(s.markerSize * scale));
    }
  }
  window->Render();
  return captureImage(window);
}

}  // namespace clogsim::render
