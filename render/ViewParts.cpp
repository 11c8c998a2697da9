#include "ViewParts.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDataSet.h>
#include <vtkDataSetMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "FlowView.h"
#include "HeadlessGL.h"

namespace clogsim::render {
namespace {

struct ControlPoint {
  double at, r, g, b;
};

// Colour maps as control points, interpolated by vtkColorTransferFunction.
// viridis: perceptually uniform and readable in grey print (matplotlib's, sampled every 0.1);
// coolwarm: Moreland's diverging map, for signed fields.
const std::vector<ControlPoint>& controlPoints(const std::string& name) {
  static const std::vector<ControlPoint> viridis{
      {0.0, 0.267, 0.005, 0.329}, {0.1, 0.283, 0.141, 0.458}, {0.2, 0.254, 0.265, 0.530},
      {0.3, 0.207, 0.372, 0.553}, {0.4, 0.164, 0.471, 0.558}, {0.5, 0.128, 0.567, 0.551},
      {0.6, 0.135, 0.659, 0.518}, {0.7, 0.208, 0.719, 0.473}, {0.8, 0.478, 0.821, 0.318},
      {0.9, 0.741, 0.873, 0.150}, {1.0, 0.993, 0.906, 0.144}};
  static const std::vector<ControlPoint> coolwarm{
      {0.0, 0.230, 0.299, 0.754}, {0.5, 0.865, 0.865, 0.865}, {1.0, 0.706, 0.016, 0.150}};
  static const std::vector<ControlPoint> grey{{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}};
  static const std::vector<ControlPoint> blueRed{{0.0, 0.15, 0.15, 1.0},
                                                 {0.25, 0.15, 0.85, 1.0},
                                                 {0.5, 0.15, 1.0, 0.15},
                                                 {0.75, 1.0, 0.85, 0.15},
                                                 {1.0, 1.0, 0.15, 0.15}};
  if (name == "viridis") return viridis;
  if (name == "coolwarm") return coolwarm;
  if (name == "grey") return grey;
  if (name == "rainbow") return blueRed;
  std::string list;
  for (const std::string& n : colourMapNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown colour map '" + name + "' (choose one of " + list + ")");
}

// A quad in normalized viewport coordinates, for the legend's colour swatches.
vtkSmartPointer<vtkActor2D> swatch(double x0, double y0, double w, double h,
                                   const std::array<double, 3>& rgb) {
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(x0, y0, 0.0);
  pts->InsertNextPoint(x0 + w, y0, 0.0);
  pts->InsertNextPoint(x0 + w, y0 + h, 0.0);
  pts->InsertNextPoint(x0, y0 + h, 0.0);
  vtkNew<vtkCellArray> quad;
  const vtkIdType ids[4] = {0, 1, 2, 3};
  quad->InsertNextCell(4, ids);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(quad);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(poly);
  mapper->SetTransformCoordinate(normalized);
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  return actor;
}

DiscState stateOf(int state) {
  return state == 1 ? DiscState::OnWall : state == 2 ? DiscState::Deposit : DiscState::Free;
}

}  // namespace

vtkSmartPointer<vtkLookupTable> makeColourTable(const std::string& name) {
  vtkNew<vtkColorTransferFunction> ctf;
  if (name == "coolwarm") ctf->SetColorSpaceToDiverging();
  for (const ControlPoint& p : controlPoints(name)) ctf->AddRGBPoint(p.at, p.r, p.g, p.b);
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  constexpr int kColours = 256;
  table->SetNumberOfTableValues(kColours);
  for (int i = 0; i < kColours; ++i) {
    double rgb[3];
    ctf->GetColor(i / double(kColours - 1), rgb);
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  return table;
}

void setTableRange(vtkLookupTable* table, const std::vector<double>& values, double valueMin,
                   double valueMax) {
  double lo = values.empty() ? 0.0 : values[0], hi = lo;
  for (double v : values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!std::isnan(valueMin)) lo = valueMin;
  if (!std::isnan(valueMax)) hi = valueMax;
  if (!(hi > lo)) hi = lo + 1.0;  // a uniform field still needs a range
  table->SetTableRange(lo, hi);
}

void makeFlat(vtkActor* actor) {
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
}

vtkSmartPointer<vtkActor> addSourceActor(vtkRenderer* renderer, vtkAlgorithm* source) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor;
}

vtkSmartPointer<vtkActor> addCellMap(vtkRenderer* renderer, vtkDataSet* data, vtkLookupTable* table) {
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetLookupTable(table);
  mapper->SetScalarModeToUseCellData();
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  makeFlat(actor);
  renderer->AddActor(actor);
  return actor;
}

double frameScale(const OffscreenContext& context) { return std::max(0.6, context.height() / 720.0); }

vtkSmartPointer<vtkScalarBarActor> addScalarBar(vtkRenderer* renderer, vtkLookupTable* table, double scale) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.88, 0.10);
  bar->SetWidth(0.11);
  bar->SetHeight(0.78);
  bar->UnconstrainedFontSizeOn();
  // Keeps the title clear of the top label, which VTK centres on the bar's end.
  bar->SetVerticalTitleSeparation(static_cast<int>(12 * scale));
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0.95, 0.95, 0.95);
    p->SetFontFamilyToArial();
    p->SetFontSize(static_cast<int>(20 * scale));
    p->BoldOff();
    p->ItalicOff();
    p->ShadowOff();
  }
  renderer->AddViewProp(bar);
  return bar;
}

std::string barTitle(const std::string& quantity, const std::string& unit) {
  return unit.empty() ? quantity : quantity + "\n(" + unit + ")";
}

vtkSmartPointer<vtkTextActor> addAnnotation(vtkRenderer* renderer, double scale) {
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->GetPositionCoordinate()->SetValue(0.02, 0.91);
  text->GetTextProperty()->SetFontFamilyToArial();
  text->GetTextProperty()->SetFontSize(static_cast<int>(28 * scale));
  text->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  renderer->AddViewProp(text);
  return text;
}

vtkSmartPointer<vtkTextActor> addSceneLabel(vtkRenderer* renderer, const std::string& text, double scale) {
  auto label = vtkSmartPointer<vtkTextActor>::New();
  label->SetInput(text.c_str());
  label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  label->GetTextProperty()->SetFontFamilyToArial();
  label->GetTextProperty()->SetFontSize(static_cast<int>(22 * scale));
  label->GetTextProperty()->SetColor(0.8, 0.8, 0.8);
  renderer->AddViewProp(label);
  return label;
}

std::array<unsigned char, 3> stateColour(int state) {
  const std::array<double, 3> rgb = discColour(stateOf(state));
  return {static_cast<unsigned char>(std::lround(255 * rgb[0])),
          static_cast<unsigned char>(std::lround(255 * rgb[1])),
          static_cast<unsigned char>(std::lround(255 * rgb[2]))};
}

StateLegend::StateLegend(vtkRenderer* renderer, const OffscreenContext& context, double scale) {
  const double box = 16.0 * scale;  // pixels
  const double w = box / context.width(), h = box / context.height();
  const char* names[3] = {"free", "on the wall", "in a deposit"};
  double x = 0.30;
  for (int k = 0; k < 3; ++k) {
    swatches_.push_back(swatch(x, 0.035, w, h, discColour(stateOf(k))));
    renderer->AddViewProp(swatches_.back());
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(names[k]);
    label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label->GetPositionCoordinate()->SetValue(x + w + 6.0 / context.width(), 0.035 + 0.5 * h);
    label->GetTextProperty()->SetFontFamilyToArial();
    label->GetTextProperty()->SetFontSize(static_cast<int>(20 * scale));
    label->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    renderer->AddViewProp(label);
    labels_.push_back(label);
    x += w +
         (static_cast<double>(std::string(names[k]).size()) * 10.5 * scale + 30.0 * scale) / context.width();
  }
}

void StateLegend::setVisible(bool visible) {
  for (auto& a : swatches_) a->SetVisibility(visible);
  for (auto& a : labels_) a->SetVisibility(visible);
}

}  // namespace clogsim::render
