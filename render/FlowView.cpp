#include "FlowView.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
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
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "HeadlessGL.h"
#include "ImageIO.h"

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
  static const std::vector<ControlPoint> blueRed{
      {0.0, 0.15, 0.15, 1.0}, {0.25, 0.15, 0.85, 1.0}, {0.5, 0.15, 1.0, 0.15}, {0.75, 1.0, 0.85, 0.15},
      {1.0, 1.0, 0.15, 0.15}};
  if (name == "viridis") return viridis;
  if (name == "coolwarm") return coolwarm;
  if (name == "grey") return grey;
  if (name == "rainbow") return blueRed;
  std::string list;
  for (const std::string& n : colourMapNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown colour map '" + name + "' (choose one of " + list + ")");
}

vtkSmartPointer<vtkLookupTable> makeTable(const std::string& name) {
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

void makeFlat(vtkActor* actor) {
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
}

// A quad in normalized viewport coordinates, for the legend's colour swatches.
vtkSmartPointer<vtkActor2D> swatch(double x0, double y0, double w, double h, const std::array<double, 3>& rgb) {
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

}  // namespace

std::array<double, 3> discColour(DiscState state) {
  switch (state) {
    case DiscState::OnWall: return {1.0, 0.50, 0.05};   // orange
    case DiscState::Deposit: return {0.93, 0.16, 0.62}; // magenta
    default: return {0.97, 0.97, 0.97};                 // white
  }
}

std::vector<std::string> colourMapNames() { return {"viridis", "coolwarm", "grey", "rainbow"}; }

FlowView::FlowView(OffscreenContext& context, const FlowViewOptions& options)
    : context_(context), options_(options) {
  table_ = makeTable(options.colourMap);  // first: an unknown name fails before any GL work
  window_ = makeRenderWindow(context);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.08, 0.09, 0.12);
  window_->AddRenderer(renderer_);

  grid_ = vtkSmartPointer<vtkImageData>::New();
  vtkNew<vtkDataSetMapper> fieldMapper;
  fieldMapper->SetInputData(grid_);
  fieldMapper->SetLookupTable(table_);
  fieldMapper->SetScalarModeToUseCellData();
  fieldMapper->UseLookupTableScalarRangeOn();
  fieldMapper->ScalarVisibilityOn();
  vtkNew<vtkActor> fieldActor;
  fieldActor->SetMapper(fieldMapper);
  makeFlat(fieldActor);
  renderer_->AddActor(fieldActor);

  for (int k = 0; k < 2; ++k) {
    walls_.push_back(vtkSmartPointer<vtkPlaneSource>::New());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(walls_.back()->GetOutputPort());
    vtkNew<vtkActor> wall;
    wall->SetMapper(mapper);
    wall->GetProperty()->SetColor(0.55, 0.55, 0.58);
    makeFlat(wall);
    renderer_->AddActor(wall);
  }

  const double scale = std::max(0.6, context.height() / 720.0);
  bar_ = vtkSmartPointer<vtkScalarBarActor>::New();
  bar_->SetLookupTable(table_);
  bar_->SetNumberOfLabels(5);
  bar_->SetLabelFormat("%.3g");
  bar_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar_->GetPositionCoordinate()->SetValue(0.88, 0.10);
  bar_->SetWidth(0.11);
  bar_->SetHeight(0.78);
  bar_->UnconstrainedFontSizeOn();
  // Keeps the title clear of the top label, which VTK centres on the bar's end.
  bar_->SetVerticalTitleSeparation(static_cast<int>(12 * scale));
  for (vtkTextProperty* p : {bar_->GetTitleTextProperty(), bar_->GetLabelTextProperty()}) {
    p->SetColor(0.95, 0.95, 0.95);
    p->SetFontFamilyToArial();
    p->SetFontSize(static_cast<int>(20 * scale));
    p->BoldOff();
    p->ItalicOff();
    p->ShadowOff();
  }
  renderer_->AddViewProp(bar_);

  text_ = vtkSmartPointer<vtkTextActor>::New();
  text_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text_->GetPositionCoordinate()->SetValue(0.02, 0.91);
  text_->GetTextProperty()->SetFontFamilyToArial();
  text_->GetTextProperty()->SetFontSize(static_cast<int>(28 * scale));
  text_->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  renderer_->AddViewProp(text_);

  // Which way the fluid goes is not visible in a speed map; say it.
  flowLabel_ = vtkSmartPointer<vtkTextActor>::New();
  flowLabel_->SetInput("flow  -->");
  flowLabel_->GetPositionCoordinate()->SetCoordinateSystemToWorld();
  flowLabel_->GetTextProperty()->SetFontFamilyToArial();
  flowLabel_->GetTextProperty()->SetFontSize(static_cast<int>(22 * scale));
  flowLabel_->GetTextProperty()->SetColor(0.8, 0.8, 0.8);
  flowLabel_->GetTextProperty()->SetVerticalJustificationToTop();
  renderer_->AddViewProp(flowLabel_);

  // Discs: filled polygons coloured per cell (direct RGB), with a dark outline
  // so touching discs stay apart; slightly in front of the field.
  discs_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPolyDataMapper> discMapper;
  discMapper->SetInputData(discs_);
  discMapper->SetScalarModeToUseCellData();
  discMapper->SetColorModeToDirectScalars();
  discMapper->ScalarVisibilityOn();
  discActor_ = vtkSmartPointer<vtkActor>::New();
  discActor_->SetMapper(discMapper);
  discActor_->SetPosition(0.0, 0.0, 0.5);
  makeFlat(discActor_);
  renderer_->AddActor(discActor_);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputData(discs_);
  outlineMapper->ScalarVisibilityOff();
  discOutline_ = vtkSmartPointer<vtkActor>::New();
  discOutline_->SetMapper(outlineMapper);
  discOutline_->SetPosition(0.0, 0.0, 0.6);
  discOutline_->GetProperty()->SetRepresentationToWireframe();
  discOutline_->GetProperty()->SetColor(0.05, 0.05, 0.08);
  discOutline_->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, scale)));
  makeFlat(discOutline_);
  renderer_->AddActor(discOutline_);

  // The legend of the disc colours: a row of swatches under the capillary.
  const double box = 16.0 * scale;  // pixels
  const double w = box / context.width(), h = box / context.height();
  const char* names[3] = {"free", "on the wall", "in a deposit"};
  const DiscState states[3] = {DiscState::Free, DiscState::OnWall, DiscState::Deposit};
  double x = 0.30;
  for (int k = 0; k < 3; ++k) {
    legendSwatches_.push_back(swatch(x, 0.035, w, h, discColour(states[k])));
    renderer_->AddViewProp(legendSwatches_.back());
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(names[k]);
    label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label->GetPositionCoordinate()->SetValue(x + w + 6.0 / context.width(), 0.035 + 0.5 * h);
    label->GetTextProperty()->SetFontFamilyToArial();
    label->GetTextProperty()->SetFontSize(static_cast<int>(20 * scale));
    label->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    renderer_->AddViewProp(label);
    legendLabels_.push_back(label);
    x += w + (static_cast<double>(std::string(names[k]).size()) * 10.5 * scale + 30.0 * scale) / context.width();
  }
}

FlowView::~FlowView() = default;

void FlowView::setDiscs(const DiscSet& discs, double length) {
  // Screen x = the simulation's y (along), screen y = its x (across). A disc
  // cut by the periodic end of the capillary is drawn at both ends, clipped.
  constexpr int kSides = 40;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("state colour");
  auto addDisc = [&](double cx, double cy, double r, const std::array<double, 3>& rgb) {
    std::vector<vtkIdType> ids(kSides);
    for (int k = 0; k < kSides; ++k) {
      // Clamping x to the capillary clips a disc (convex) at its ends exactly.
      const double a = 2.0 * M_PI * k / kSides;
      const double x = std::clamp(cx + r * std::cos(a), 0.0, length);
      ids[k] = pts->InsertNextPoint(x, cy + r * std::sin(a), 0.0);
    }
    polys->InsertNextCell(kSides, ids.data());
    const unsigned char c[3] = {static_cast<unsigned char>(std::lround(255 * rgb[0])),
                                static_cast<unsigned char>(std::lround(255 * rgb[1])),
                                static_cast<unsigned char>(std::lround(255 * rgb[2]))};
    colours->InsertNextTypedTuple(c);
  };
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const int s = discs.state[i];
    const auto rgb = discColour(s == 1 ? DiscState::OnWall : s == 2 ? DiscState::Deposit : DiscState::Free);
    const double r = discs.radius[i];
    addDisc(discs.y[i], discs.x[i], r, rgb);
    if (discs.y[i] - r < 0.0) addDisc(discs.y[i] + length, discs.x[i], r, rgb);
    if (discs.y[i] + r > length) addDisc(discs.y[i] - length, discs.x[i], r, rgb);
  }
  discs_->Initialize();
  discs_->SetPoints(pts);
  discs_->SetPolys(polys);
  discs_->GetCellData()->SetScalars(colours);
  discs_->Modified();
  const bool any = discs.size() > 0;
  discActor_->SetVisibility(any);
  discOutline_->SetVisibility(any);
  for (auto& a : legendSwatches_) a->SetVisibility(any);
  for (auto& a : legendLabels_) a->SetVisibility(any);
}

void FlowView::frameCamera(const FlowField& field) {
  const double length = field.nx * field.cellSize;
  const double width = field.ny * field.cellSize;
  const double t = options_.wallThickness;
  walls_[0]->SetOrigin(0.0, -t, 0.0);
  walls_[0]->SetPoint1(length, -t, 0.0);
  walls_[0]->SetPoint2(0.0, 0.0, 0.0);
  walls_[1]->SetOrigin(0.0, width, 0.0);
  walls_[1]->SetPoint1(length, width, 0.0);
  walls_[1]->SetPoint2(0.0, width + t, 0.0);
  flowLabel_->GetPositionCoordinate()->SetValue(0.0, -1.5 * t, 0.0);

  // The capillary and its walls fill 82 % of the width (the right-hand strip
  // holds the scalar bar) and at most 70 % of the height (the top holds the
  // annotation); a parallel projection keeps a0 the same on both axes.
  const double aspect = static_cast<double>(context_.width()) / context_.height();
  const double visibleWidth = std::max(length / 0.82, (width + 2 * t) / 0.70 * aspect);
  const double left = 0.03 * visibleWidth;
  const double cx = -left + 0.5 * visibleWidth;
  const double cy = 0.5 * width + 0.04 * visibleWidth / aspect;  // a little below the annotation
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx, cy, 100.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * visibleWidth / aspect);
  renderer_->ResetCameraClippingRange();
}

vtkSmartPointer<vtkImageData> FlowView::render(const FlowField& field, const std::string& annotation) {
  return render(field, DiscSet{}, annotation);
}

vtkSmartPointer<vtkImageData> FlowView::render(const FlowField& field, const DiscSet& discs,
                                               const std::string& annotation) {
  discs.check();
  if (field.nx < 1 || field.ny < 1 || field.cellSize <= 0.0 ||
      field.values.size() != static_cast<std::size_t>(field.nx) * static_cast<std::size_t>(field.ny)) {
    throw std::invalid_argument("flow field of " + std::to_string(field.nx) + " x " + std::to_string(field.ny) +
                                " cells has " + std::to_string(field.values.size()) + " values");
  }
  if (field.nx != shownNx_ || field.ny != shownNy_ || field.cellSize != shownCell_) {
    grid_->SetDimensions(field.nx + 1, field.ny + 1, 1);  // points at cell corners; values per cell
    grid_->SetSpacing(field.cellSize, field.cellSize, 1.0);
    grid_->SetOrigin(0.0, 0.0, 0.0);
    frameCamera(field);
    shownNx_ = field.nx;
    shownNy_ = field.ny;
    shownCell_ = field.cellSize;
  }
  vtkNew<vtkDoubleArray> values;
  values->SetName(field.quantity.c_str());
  values->SetNumberOfValues(static_cast<vtkIdType>(field.values.size()));
  double lo = field.values[0], hi = field.values[0];
  for (std::size_t i = 0; i < field.values.size(); ++i) {
    values->SetValue(static_cast<vtkIdType>(i), field.values[i]);
    lo = std::min(lo, field.values[i]);
    hi = std::max(hi, field.values[i]);
  }
  grid_->GetCellData()->SetScalars(values);
  if (!std::isnan(options_.valueMin)) lo = options_.valueMin;
  if (!std::isnan(options_.valueMax)) hi = options_.valueMax;
  if (!(hi > lo)) hi = lo + 1.0;  // a uniform field still needs a range
  table_->SetTableRange(lo, hi);

  const std::string title = field.unit.empty() ? field.quantity : field.quantity + "\n(" + field.unit + ")";
  bar_->SetTitle(title.c_str());
  text_->SetInput(annotation.c_str());
  setDiscs(discs, field.nx * field.cellSize);
  window_->Render();
  return captureImage(window_);
}

}  // namespace clogsim::render
