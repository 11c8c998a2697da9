#include "PerspectiveView.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkOutlineSource.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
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
namespace {

// Where the box goes in the frame, in normalized viewport coordinates: clear
// of the annotation (top), the scalar bar (right) and the legend (bottom).
constexpr double kLeft = 0.02, kRight = 0.85, kBottom = 0.12, kTop = 0.86;
// The camera: above the near side (x = Lx) of the inlet, looking down by
// kElevation and turned from looking across the slot (-x) towards looking
// along it (+y) by kAzimuth; the vertical view angle.
constexpr double kElevationDeg = 28.0, kAzimuthDeg = 60.0, kViewAngleDeg = 30.0;
// The flow arrow's tip radius, of its length.
constexpr double kArrowTip = 0.06;

// An image of cellsX x cellsY x cellsZ cells of side h from `origin`; one of
// the counts 0 makes it a flat plane of cells.
void shapePlane(vtkImageData* image, int cellsX, int cellsY, int cellsZ, double h, const double origin[3]) {
  image->SetDimensions(cellsX + 1, cellsY + 1, cellsZ + 1);
  image->SetSpacing(h, h, h);
  image->SetOrigin(origin[0], origin[1], origin[2]);
}

void setCellValues(vtkImageData* image, const std::vector<double>& v, const std::string& name) {
  vtkNew<vtkDoubleArray> values;
  values->SetName(name.c_str());
  values->SetNumberOfValues(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) values->SetValue(static_cast<vtkIdType>(i), v[i]);
  image->GetCellData()->SetScalars(values);
}

}  // namespace

PerspectiveView::PerspectiveView(OffscreenContext& context, const PerspectiveOptions& options)
    : context_(context), options_(options) {
  table_ = makeColourTable(options.colourMap);  // first: an unknown name fails before any GL work
  window_ = makeRenderWindow(context);
  window_->SetAlphaBitPlanes(1);  // depth peeling of the translucent walls
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.08, 0.09, 0.12);
  renderer_->SetUseDepthPeeling(true);
  renderer_->SetMaximumNumberOfPeels(8);
  renderer_->SetOcclusionRatio(0.0);
  window_->AddRenderer(renderer_);

  layer_ = vtkSmartPointer<vtkImageData>::New();
  section_ = vtkSmartPointer<vtkImageData>::New();
  addCellMap(renderer_, layer_, table_);
  sectionActor_ = addCellMap(renderer_, section_, table_);
  sectionActor_->SetVisibility(options.section);
  buildBox();

  const double scale = frameScale(context);
  bar_ = addScalarBar(renderer_, table_, scale);
  text_ = addAnnotation(renderer_, scale);
  flowLabel_ = addSceneLabel(renderer_, "flow", scale);
  flowLabel_->GetTextProperty()->SetVerticalJustificationToCentered();
  legend_ = std::make_unique<StateLegend>(renderer_, context, scale);
}

PerspectiveView::~PerspectiveView() = default;

// The walls as translucent lit panes, the box's edges as lines, the spheres as glyphs.
void PerspectiveView::buildBox() {
  for (int k = 0; k < 4; ++k) {
    walls_.push_back(vtkSmartPointer<vtkPlaneSource>::New());
    vtkActor* wall = addSourceActor(renderer_, walls_.back());
    wall->GetProperty()->SetColor(0.72, 0.76, 0.82);
    wall->GetProperty()->SetOpacity(options_.wallOpacity);
    wall->GetProperty()->SetAmbient(0.35);
    wall->GetProperty()->SetDiffuse(0.65);
    wall->SetVisibility(k < 2 ? options_.wallsX : options_.wallsZ);
  }
  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipRadius(kArrowTip);
  arrow->SetShaftRadius(0.35 * kArrowTip);
  arrow->SetTipLength(0.25);
  arrow->SetTipResolution(24);
  arrow->SetShaftResolution(24);
  arrow_ = addSourceActor(renderer_, arrow);
  arrow_->SetOrientation(0.0, 0.0, 90.0);  // the source's +x along +y
  arrow_->GetProperty()->SetColor(0.8, 0.8, 0.8);
  edges_ = vtkSmartPointer<vtkOutlineSource>::New();
  vtkActor* edges = addSourceActor(renderer_, edges_);
  edges->GetProperty()->SetColor(0.85, 0.85, 0.85);
  edges->GetProperty()->SetLineWidth(static_cast<float>(std::max(1.0, frameScale(context_))));
  makeFlat(edges);

  centres_ = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(1.0);
  ball->SetThetaResolution(24);
  ball->SetPhiResolution(16);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(centres_);
  glyphs->SetSourceConnection(ball->GetOutputPort());
  glyphs->SetScaleArray("radius");
  glyphs->SetScaleModeToScaleByMagnitude();
  glyphs->ScalingOn();
  glyphs->SetScalarModeToUsePointFieldData();
  glyphs->SelectColorArray("state colour");
  glyphs->SetColorModeToDirectScalars();
  glyphs->ScalarVisibilityOn();
  spheres_ = vtkSmartPointer<vtkActor>::New();
  spheres_->SetMapper(glyphs);
  spheres_->GetProperty()->SetAmbient(0.3);
  spheres_->GetProperty()->SetDiffuse(0.7);
  spheres_->GetProperty()->SetSpecular(0.2);
  renderer_->AddActor(spheres_);
}

void PerspectiveView::frameBox(const SpeedVolume& field) {
  const double h = field.cellSize, lx = field.nx * h, ly = field.ny * h, lz = field.nz * h;
  const double planes[4][9] = {{0, 0, 0, 0, ly, 0, 0, 0, lz},      // x = 0
                               {lx, 0, 0, lx, ly, 0, lx, 0, lz},   // x = Lx
                               {0, 0, 0, lx, 0, 0, 0, ly, 0},      // z = 0
                               {0, 0, lz, lx, 0, lz, 0, ly, lz}};  // z = Lz
  for (int k = 0; k < 4; ++k) {
    walls_[k]->SetOrigin(planes[k][0], planes[k][1], planes[k][2]);
    walls_[k]->SetPoint1(planes[k][3], planes[k][4], planes[k][5]);
    walls_[k]->SetPoint2(planes[k][6], planes[k][7], planes[k][8]);
  }
  const double bounds[6] = {0.0, lx, 0.0, ly, 0.0, lz};
  edges_->SetBounds(bounds);
  // An arrow along the flow beside the near lower edge, from the inlet on, named at its tip.
  const double gap = 0.12 * std::max(lx, lz), length = 0.25 * ly;
  arrow_->SetScale(length);
  arrow_->SetPosition(lx + gap, 0.04 * ly, 0.0);
  flowLabel_->GetPositionCoordinate()->SetValue(lx + gap, 0.04 * ly + 1.05 * length, 0.0);
  const double framed[6] = {0.0, lx + gap + kArrowTip * length, 0.0, ly, 0.0, lz};
  aimCamera(framed);
}

// Looks at the box along a fixed direction from the distance at which all
// eight corners fit the box's part of the frame, then zooms and shifts the
// picture so that the box's outline fills that part.
void PerspectiveView::aimCamera(const double b[6]) {
  const double el = vtkMath::RadiansFromDegrees(kElevationDeg), az = vtkMath::RadiansFromDegrees(kAzimuthDeg);
  const double f[3] = {-std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el)};  // forward
  double right[3], up[3];
  const double zUp[3] = {0.0, 0.0, 1.0};
  vtkMath::Cross(f, zUp, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, f, up);
  const double aspect = static_cast<double>(context_.width()) / context_.height();
  const double tanV = std::tan(vtkMath::RadiansFromDegrees(0.5 * kViewAngleDeg)), tanH = tanV * aspect;
  const double centre[3] = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])};
  double corners[8][3];
  for (int k = 0; k < 8; ++k) {
    const double p[3] = {b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)]};
    for (int a = 0; a < 3; ++a) corners[k][a] = p[a] - centre[a];
  }
  double distance = 0.0;  // every corner within the half-frame: |r.p| <= tan (D + f.p)
  for (const auto& p : corners)
    distance = std::max({distance, std::fabs(vtkMath::Dot(p, right)) / tanH - vtkMath::Dot(p, f),
                         std::fabs(vtkMath::Dot(p, up)) / tanV - vtkMath::Dot(p, f)});
  distance *= 1.05;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};  // the outline on screen, -1 .. 1
  for (const auto& p : corners) {
    const double depth = distance + vtkMath::Dot(p, f);
    const double s[2] = {vtkMath::Dot(p, right) / (depth * tanH), vtkMath::Dot(p, up) / (depth * tanV)};
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], s[a]), hi[a] = std::max(hi[a], s[a]);
  }
  const double zoom =
      std::min(2.0 * (kRight - kLeft) / (hi[0] - lo[0]), 2.0 * (kTop - kBottom) / (hi[1] - lo[1]));
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetViewAngle(2.0 * vtkMath::DegreesFromRadians(std::atan(tanV / zoom)));  // screen positions x zoom
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - distance * f[0], centre[1] - distance * f[1], centre[2] - distance * f[2]);
  camera->SetViewUp(up);
  // Moves the zoomed outline's middle to the middle of the box's part of the frame.
  camera->SetWindowCenter(zoom * 0.5 * (lo[0] + hi[0]) - (kLeft + kRight - 1.0),
                          zoom * 0.5 * (lo[1] + hi[1]) - (kBottom + kTop - 1.0));
  renderer_->ResetCameraClippingRange();
}

// The z layer (through the middle of its cells) and the inlet's cross-section (its first cells, at y = 0).
void PerspectiveView::setSlices(const SpeedVolume& field) {
  const FlowField layer = field.layer(options_.sliceZ);  // checks the field and the layer index
  const int k = field.layerIndex(options_.sliceZ);
  const double h = field.cellSize;
  const double layerOrigin[3] = {0.0, 0.0, (k + 0.5) * h};
  shapePlane(layer_, field.nx, field.ny, 0, h, layerOrigin);
  std::vector<double> cells(static_cast<std::size_t>(field.nx) * field.ny);
  for (int iy = 0; iy < field.ny; ++iy)
    for (int ix = 0; ix < field.nx; ++ix)
      cells[static_cast<std::size_t>(ix) + static_cast<std::size_t>(field.nx) * iy] =
          layer.values[static_cast<std::size_t>(iy) + static_cast<std::size_t>(layer.nx) * ix];
  setCellValues(layer_, cells, field.quantity);

  const double sectionOrigin[3] = {0.0, 0.0, 0.0};
  shapePlane(section_, field.nx, 0, field.nz, h, sectionOrigin);
  std::vector<double> end(static_cast<std::size_t>(field.nx) * field.nz);
  for (int iz = 0; iz < field.nz; ++iz)
    for (int ix = 0; ix < field.nx; ++ix)
      end[static_cast<std::size_t>(ix) + static_cast<std::size_t>(field.nx) * iz] = field.at(ix, 0, iz);
  setCellValues(section_, end, field.quantity);
  if (options_.section) cells.insert(cells.end(), end.begin(), end.end());
  setTableRange(table_, cells, options_.valueMin, options_.valueMax);
}

void PerspectiveView::setSpheres(const SphereSet& spheres) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("state colour");
  colours->SetNumberOfComponents(3);
  const DiscSet& d = spheres.discs;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    pts->InsertNextPoint(d.x[i], d.y[i], spheres.z[i]);
    radius->InsertNextValue(d.radius[i]);
    colours->InsertNextTypedTuple(stateColour(d.state[i]).data());
  }
  centres_->Initialize();
  centres_->SetPoints(pts);
  centres_->GetPointData()->AddArray(radius);
  centres_->GetPointData()->AddArray(colours);
  centres_->Modified();
  const bool any = spheres.size() > 0;
  spheres_->SetVisibility(any);
  legend_->setVisible(any);
}

vtkSmartPointer<vtkImageData> PerspectiveView::render(const SpeedVolume& field, const SphereSet& spheres,
                                                      const std::string& annotation) {
  spheres.check();
  field.check();
  setSlices(field);
  if (field.nx != shownNx_ || field.ny != shownNy_ || field.nz != shownNz_ || field.cellSize != shownCell_) {
    frameBox(field);
    shownNx_ = field.nx, shownNy_ = field.ny, shownNz_ = field.nz;
    shownCell_ = field.cellSize;
  }
  setSpheres(spheres);
  bar_->SetTitle(barTitle(field.quantity, field.unit).c_str());
  text_->SetInput(annotation.c_str());
  window_->Render();
  return captureImage(window_);
}

}  // namespace clogsim::render
