#include "FlowView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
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
#include "ViewParts.h"

namespace clogsim::render {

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
  table_ = makeColourTable(options.colourMap);  // first: an unknown name fails before any GL work
  window_ = makeRenderWindow(context);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.08, 0.09, 0.12);
  window_->AddRenderer(renderer_);

  grid_ = vtkSmartPointer<vtkImageData>::New();
  addCellMap(renderer_, grid_, table_);

  for (int k = 0; k < 2; ++k) {
    walls_.push_back(vtkSmartPointer<vtkPlaneSource>::New());
    vtkActor* wall = addSourceActor(renderer_, walls_.back());
    wall->GetProperty()->SetColor(0.55, 0.55, 0.58);
    makeFlat(wall);
  }

  const double scale = frameScale(context);
  bar_ = addScalarBar(renderer_, table_, scale);
  text_ = addAnnotation(renderer_, scale);

  // Which way the fluid goes is not visible in a speed map; say it.
  flowLabel_ = addSceneLabel(renderer_, "flow  -->", scale);
  flowLabel_->GetTextProperty()->SetVerticalJustificationToTop();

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
  legend_ = std::make_unique<StateLegend>(renderer_, context, scale);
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
  auto addDisc = [&](double cx, double cy, double r, const std::array<unsigned char, 3>& rgb) {
    std::vector<vtkIdType> ids(kSides);
    for (int k = 0; k < kSides; ++k) {
      // Clamping x to the capillary clips a disc (convex) at its ends exactly.
      const double a = 2.0 * M_PI * k / kSides;
      const double x = std::clamp(cx + r * std::cos(a), 0.0, length);
      ids[k] = pts->InsertNextPoint(x, cy + r * std::sin(a), 0.0);
    }
    polys->InsertNextCell(kSides, ids.data());
    colours->InsertNextTypedTuple(rgb.data());
  };
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const auto rgb = stateColour(discs.state[i]);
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
  legend_->setVisible(any);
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
  for (std::size_t i = 0; i < field.values.size(); ++i)
    values->SetValue(static_cast<vtkIdType>(i), field.values[i]);
  grid_->GetCellData()->SetScalars(values);
  setTableRange(table_, field.values, options_.valueMin, options_.valueMax);

  bar_->SetTitle(barTitle(field.quantity, field.unit).c_str());
  text_->SetInput(annotation.c_str());
  setDiscs(discs, field.nx * field.cellSize);
  window_->Render();
  return captureImage(window_);
}

}  // namespace clogsim::render
