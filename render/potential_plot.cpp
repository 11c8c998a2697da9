// potential_plot: the colloid pair potential of the default shape (see
// README "Colloids") for eps_cc = 2, 5, 10, 20, 50 kT as a VTK line chart,
// rendered with no X server, written as a PNG.
//   potential_plot [output.png]   (default media/potential.png)
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "HeadlessGL.h"
#include "ImageIO.h"
#include "colloids/DoubleYukawa.h"
#include "sim/Config.h"

using namespace clogsim;

int main(int argc, char** argv) {
  const std::string output = argc > 1 ? argv[1] : "media/potential.png";
  try {
    const double depths[] = {2.0, 5.0, 10.0, 20.0, 50.0};
    Config config;
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> r;
    r->SetName("r");
    table->AddColumn(r);
    std::vector<DoubleYukawa> pots;
    for (double eps : depths) {
      config.colloids.epsCC = eps;
      pots.push_back(pairPotential(config.colloids));
      vtkNew<vtkDoubleArray> col;
      col->SetName(("eps_cc = " + std::to_string(static_cast<int>(eps)) + " kT").c_str());
      table->AddColumn(col);
    }
    const int n = 400;
    const double r0 = 2.95, r1 = 4.6;
    table->SetNumberOfRows(n);
    for (int i = 0; i < n; ++i) {
      const double x = r0 + (r1 - r0) * i / (n - 1);
      table->SetValue(i, 0, x);
      for (std::size_t k = 0; k < pots.size(); ++k) table->SetValue(i, static_cast<vtkIdType>(k + 1), pots[k].energy(x));
    }
    render::OffscreenContext context(1200, 800);
    auto window = render::makeRenderWindow(context);
    vtkNew<vtkContextView> view;
    view->SetRenderWindow(window);
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
    vtkNew<vtkChartXY> chart;
    view->GetScene()->AddItem(chart);
    chart->SetTitle("double-Yukawa pair potential: r_m = 3.1, k_R = 12, k_A = 6, force and energy shifted to 0 at 4.5");
    chart->GetTitleProperties()->SetFontSize(20);
    chart->SetShowLegend(true);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(16);
    const unsigned char colours[5][3] = {{31, 119, 180}, {44, 160, 44}, {255, 127, 14}, {214, 39, 40}, {148, 103, 189}};
    for (int k = 0; k < 5; ++k) {
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(table, 0, k + 1);
      line->SetColor(colours[k][0], colours[k][1], colours[k][2], 255);
      line->SetWidth(3.0);
    }
    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    x->SetTitle("r / a0 (disc diameter sigma = 3)");
    x->SetBehavior(vtkAxis::FIXED);
    x->SetRange(r0, r1);
    vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
    y->SetTitle("phi(r) / kT");
    y->SetBehavior(vtkAxis::FIXED);
    y->SetRange(-55.0, 20.0);
    for (vtkAxis* a : {x, y}) {
      a->GetTitleProperties()->SetFontSize(18);
      a->GetLabelProperties()->SetFontSize(16);
    }
    window->Render();
    auto image = render::captureImage(window);
    render::writePng(image, output);
    std::printf("wrote %s\n", output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "potential_plot: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
