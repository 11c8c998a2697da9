#include "DepositKymograph.h"

#include <vtkAxis.h>
#include <vtkChartHistogram2D.h>
#include <vtkColorLegend.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPointData.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ChartStyle.h"
#include "HeadlessGL.h"
#include "ImageIO.h"

namespace clogsim::render {
namespace {

void styleAxis(vtkAxis* axis, const std::string& title, double scale) {
  styleChartAxis(axis, title, scale, 20, 17);
}

// Clean glass to thick deposit: pale, then amber to dark brown, the colour
// asphaltene deposits have (and monotonic in lightness, so grey print works).
vtkSmartPointer<vtkColorTransferFunction> coverageColours(double top) {
  auto f = vtkSmartPointer<vtkColorTransferFunction>::New();
  f->AddRGBPoint(0.0, 0.97, 0.97, 0.93);
  f->AddRGBPoint(0.25 * top, 0.99, 0.80, 0.40);
  f->AddRGBPoint(0.55 * top, 0.86, 0.45, 0.10);
  f->AddRGBPoint(0.80 * top, 0.55, 0.20, 0.05);
  f->AddRGBPoint(top, 0.22, 0.07, 0.02);
  return f;
}

double niceTop(double v) {
  v = std::max(v, 0.05);
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
    if (m * p >= v * 0.9999) return std::min(1.0, m * p);
  return std::min(1.0, 10 * p);
}

}  // namespace

void CoverageHistory::check() const {
  if (!(length > 0.0)) throw std::invalid_argument("coverage history: capillary length must be > 0");
  if (times.empty()) throw std::invalid_argument("coverage history: no rows");
  const int m = segments();
  for (int w = 0; w < walls(); ++w) {
    if (wall[w].size() != times.size())
      throw std::invalid_argument("coverage history: wall " + std::to_string(w) + " has " +
                                  std::to_string(wall[w].size()) + " rows for " +
                                  std::to_string(times.size()) + " times");
    for (const auto& row : wall[w])
      if (static_cast<int>(row.size()) != m || m < 1)
        throw std::invalid_argument("coverage history: rows of different segment counts");
  }
}

vtkSmartPointer<vtkImageData> renderDepositKymograph(OffscreenContext& context, const CoverageHistory& h,
                                               const std::string& title) {
  h.check();
  const int m = h.segments();
  const int nt = static_cast<int>(h.times.size());
  const double dt = nt > 1 ? (h.times.back() - h.times.front()) / (nt - 1) : 1.0;
  double top = 0.0;
  const int walls = h.walls();
  for (int w = 0; w < walls; ++w)
    for (const auto& row : h.wall[w])
      for (double v : row)
        if (std::isfinite(v)) top = std::max(top, v);
  top = niceTop(top);
  const auto colours = coverageColours(top);

  const double scale = std::max(0.8, context.height() / 720.0);
  auto window = makeRenderWindow(context);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(window);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

  const float W = static_cast<float>(context.width()), H = static_cast<float>(context.height());
  std::vector<vtkSmartPointer<vtkImageData>> images;
  for (int w = 0; w < walls; ++w) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(m, nt, 1);
    image->SetOrigin(0.0, h.times.front() - 0.5 * dt, 0.0);
    image->SetSpacing(h.length / m, dt, 1.0);
    image->AllocateScalars(VTK_DOUBLE, 1);
    auto* p = static_cast<double*>(image->GetScalarPointer());
    for (int k = 0; k < nt; ++k)
      for (int s = 0; s < m; ++s) {
        const double v = h.wall[w][k][s];
        p[k * m + s] = std::isfinite(v) ? v : 0.0;
      }
    images.push_back(image);

    vtkNew<vtkChartHistogram2D> chart;
    view->GetScene()->AddItem(chart);
    chart->SetInputData(image);
    chart->SetTransferFunction(colours);
    chart->SetAutoSize(false);
    // Two panels side by side under a common title (four in a 2 x 2 grid for
    // a 3-D slot, the z walls below); the right ones carry the legend.
    const bool right = w % 2 == 1;
    const float left = right ? 0.44f * W : 0.0f, width = (right ? 0.56f : 0.44f) * W;
    if (walls == 2) {
      chart->SetSize(vtkRectf(left, 0.0f, width, 0.93f * H));
    } else {
      chart->SetSize(vtkRectf(left, w < 2 ? 0.465f * H : 0.0f, width, 0.465f * H));
    }
    static const char* const names[4] = {"wall at x = 0", "wall at x = Lx", "wall at z = 0", "wall at z = Lz"};
    chart->SetTitle(names[w]);
    styleChartText(chart->GetTitleProperties(), static_cast<int>(20 * scale), true);
    styleAxis(chart->GetAxis(vtkAxis::BOTTOM), "y along the capillary (a0), flow -->", scale);
    styleAxis(chart->GetAxis(vtkAxis::LEFT), "time (" + h.timeUnit + ")", scale);
    // The axes end where the data do (the chart would pad them to round numbers).
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0.0, h.length);
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(h.times.front() - 0.5 * dt, h.times.back() + 0.5 * dt);
    chart->SetShowLegend(right);
    if (auto* legend = vtkColorLegend::SafeDownCast(chart->GetLegend())) {
      legend->SetTitle("coverage");
      styleChartText(legend->GetLabelProperties(), static_cast<int>(16 * scale));
      legend->SetVisible(right);
    }
  }
  // The common title: a text actor in the view's renderer, above both panels.
  vtkNew<vtkTextActor> heading;
  heading->SetInput(title.c_str());
  heading->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  heading->GetPositionCoordinate()->SetValue(0.5, 0.985);
  styleChartText(heading->GetTextProperty(), static_cast<int>(24 * scale), true);
  heading->GetTextProperty()->SetJustificationToCentered();
  heading->GetTextProperty()->SetVerticalJustificationToTop();
  view->GetRenderer()->AddViewProp(heading);
  window->Render();
  return captureImage(window);
}

}  // namespace clogsim::render
