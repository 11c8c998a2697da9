#include "FlowView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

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

}  // namespace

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
}

FlowView::~FlowView() = default;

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
  window_->Render();
  return captureImage(window_);
}

}  // namespace clogsim::render
