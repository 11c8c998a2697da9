#include "DemoScene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "HeadlessGL.h"
#include "ImageIO.h"

namespace clogsim::render {

DemoScene DemoScene::example() {
  DemoScene scene;
  scene.discs = {
      {12.0, 2.0, 3.0, 0.05},  {30.0, -4.0, 3.5, 0.30}, {50.0, 3.0, 4.0, 0.55},
      {68.0, -2.5, 3.0, 0.80}, {86.0, 1.0, 3.5, 0.98},
  };
  return scene;
}

vtkSmartPointer<vtkLookupTable> makeValueLookupTable(const DemoScene& scene) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetTableRange(scene.valueMin, scene.valueMax);
  table->SetHueRange(0.667, 0.0);  // blue (slow) to red (fast)
  table->SetSaturationRange(0.85, 0.85);
  table->SetValueRange(1.0, 1.0);
  table->SetNumberOfTableValues(256);
  table->Build();
  return table;
}

std::array<unsigned char, 3> discColour(const DemoScene& scene, double value) {
  const unsigned char* rgba = makeValueLookupTable(scene)->MapValue(value);
  return {rgba[0], rgba[1], rgba[2]};
}

namespace {

// Flat, unlit colour: a 2-D picture should show the colour the table gives.
void makeFlat(vtkActor* actor) {
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
}

vtkNew<vtkActor> wallBar(double x0, double x1, double y0, double y1) {
  vtkNew<vtkPlaneSource> rectangle;
  rectangle->SetOrigin(x0, y0, 0.0);
  rectangle->SetPoint1(x1, y0, 0.0);
  rectangle->SetPoint2(x0, y1, 0.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(rectangle->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.55, 0.55, 0.58);
  makeFlat(actor);
  return actor;
}

}  // namespace

void buildDemoScene(vtkRenderer* renderer, const DemoScene& scene, double aspect) {
  renderer->SetBackground(0.08, 0.09, 0.12);

  const double halfWidth = 0.5 * scene.channelWidth;
  renderer->AddActor(wallBar(0.0, scene.channelLength, halfWidth, halfWidth + scene.wallThickness));
  renderer->AddActor(wallBar(0.0, scene.channelLength, -halfWidth - scene.wallThickness, -halfWidth));

  // Discs: one unit disc glyph placed, scaled and coloured per point.
  vtkNew<vtkPoints> centres;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  vtkNew<vtkDoubleArray> value;
  value->SetName("value");
  for (const DemoDisc& d : scene.discs) {
    centres->InsertNextPoint(d.x, d.y, 0.0);
    radius->InsertNextValue(d.radius);
    value->InsertNextValue(d.value);
  }
  vtkNew<vtkPolyData> discData;
  discData->SetPoints(centres);
  discData->GetPointData()->AddArray(radius);
  discData->GetPointData()->AddArray(value);

  vtkNew<vtkRegularPolygonSource> unitDisc;
  unitDisc->SetNumberOfSides(96);
  unitDisc->SetRadius(1.0);
  unitDisc->SetCenter(0.0, 0.0, 0.0);
  unitDisc->SetNormal(0.0, 0.0, 1.0);
  unitDisc->GeneratePolygonOn();
  unitDisc->GeneratePolylineOff();

  auto table = makeValueLookupTable(scene);
  vtkNew<vtkGlyph3DMapper> discMapper;
  discMapper->SetInputData(discData);
  discMapper->SetSourceConnection(unitDisc->GetOutputPort());
  discMapper->OrientOff();
  discMapper->ScalingOn();
  discMapper->SetScaleArray("radius");
  discMapper->SetScaleModeToScaleByMagnitude();
  discMapper->SetScaleFactor(1.0);
  discMapper->ScalarVisibilityOn();
  discMapper->SetScalarModeToUsePointFieldData();
  discMapper->SelectColorArray("value");
  discMapper->SetLookupTable(table);
  discMapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> discs;
  discs->SetMapper(discMapper);
  makeFlat(discs);
  renderer->AddActor(discs);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(table);
  bar->SetTitle(scene.valueTitle.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.2f");
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.89, 0.12);
  bar->SetWidth(0.09);
  bar->SetHeight(0.76);
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0.95, 0.95, 0.95);
    p->SetFontSize(20);
    p->BoldOff();
    p->ItalicOff();
    p->ShadowOff();
  }
  renderer->AddViewProp(bar);

  vtkNew<vtkTextActor> caption;
  caption->SetInput(scene.caption.c_str());
  caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption->GetPositionCoordinate()->SetValue(0.02, 0.92);
  caption->GetTextProperty()->SetFontSize(30);
  caption->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  caption->GetTextProperty()->SetFontFamilyToArial();
  renderer->AddViewProp(caption);

  // Parallel projection looking down -z; the channel fills 80 % of the
  // width, leaving the right-hand strip for the scalar bar.
  const double visibleWidth = scene.channelLength / 0.8;
  const double leftMargin = 0.04 * visibleWidth;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  const double cx = -leftMargin + 0.5 * visibleWidth;
  camera->SetFocalPoint(cx, 0.0, 0.0);
  camera->SetPosition(cx, 0.0, 100.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * visibleWidth / aspect);
  renderer->ResetCameraClippingRange();
}

DemoFrame renderDemoScene(OffscreenContext& context, const DemoScene& scene) {
  auto window = makeRenderWindow(context);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  buildDemoScene(renderer, scene, static_cast<double>(context.width()) / context.height());
  window->Render();

  DemoFrame frame;
  frame.image = captureImage(window);
  for (const DemoDisc& d : scene.discs) {
    renderer->SetWorldPoint(d.x, d.y, 0.0, 1.0);
    renderer->WorldToDisplay();
    const double* p = renderer->GetDisplayPoint();
    frame.discPixels.push_back({p[0], p[1]});
  }
  frame.pixelsPerUnit = context.height() / (2.0 * renderer->GetActiveCamera()->GetParallelScale());
  return frame;
}

}  // namespace clogsim::render
