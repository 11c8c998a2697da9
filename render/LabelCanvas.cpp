#include "LabelCanvas.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageActor.h>
#include <vtkImageMapper3D.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <stdexcept>

#include "HeadlessGL.h"
#include "ImageIO.h"

namespace clogsim::render {

LabelCanvas::LabelCanvas(OffscreenContext& context) : context_(context) {
  window_ = makeRenderWindow(context);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetBackground(0.0, 0.0, 0.0);
  window_->AddRenderer(renderer_);
  // The picture as an image actor in the opaque pass (text comes after it in
  // the overlay pass), one pixel per image pixel: a parallel camera whose
  // view is exactly the image, pixel centres at integer coordinates.
  picture_ = vtkSmartPointer<vtkImageActor>::New();
  picture_->InterpolateOff();
  picture_->ForceOpaqueOn();
  renderer_->AddActor(picture_);
  const double w = context.width(), h = context.height();
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.5 * (w - 1), 0.5 * (h - 1), 0.0);
  camera->SetPosition(0.5 * (w - 1), 0.5 * (h - 1), 100.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * h);
  camera->SetClippingRange(1.0, 1000.0);
}

LabelCanvas::~LabelCanvas() = default;

vtkSmartPointer<vtkImageData> LabelCanvas::render(vtkImageData* image,
                                                  const std::vector<ImageLabel>& labels) {
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != context_.width() || dims[1] != context_.height())
    throw std::invalid_argument("label canvas: image of " + std::to_string(dims[0]) + "x" +
                                std::to_string(dims[1]) + " on a " + std::to_string(context_.width()) + "x" +
                                std::to_string(context_.height()) + " context");
  picture_->GetMapper()->SetInputData(image);
  std::vector<vtkSmartPointer<vtkTextActor>> texts;
  for (const ImageLabel& l : labels) {
    auto t = vtkSmartPointer<vtkTextActor>::New();
    t->SetInput(l.text.c_str());
    t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    t->GetPositionCoordinate()->SetValue(l.x / context_.width(), l.y / context_.height());
    vtkTextProperty* p = t->GetTextProperty();
    p->SetFontFamilyToArial();
    p->SetFontSize(l.fontSize);
    p->SetColor(l.colour[0], l.colour[1], l.colour[2]);
    p->SetBold(l.bold);
    p->ItalicOff();
    p->ShadowOff();
    p->SetJustification(l.align == ImageLabel::Align::Left    ? VTK_TEXT_LEFT
                        : l.align == ImageLabel::Align::Right ? VTK_TEXT_RIGHT
                                                              : VTK_TEXT_CENTERED);
    p->SetVerticalJustification(l.top ? VTK_TEXT_TOP : VTK_TEXT_BOTTOM);
    if (l.backdrop) {
      const double grey = (l.colour[0] + l.colour[1] + l.colour[2]) / 3.0 > 0.5 ? 0.0 : 1.0;
      p->SetBackgroundColor(grey, grey, grey);
      p->SetBackgroundOpacity(0.55);
    }
    renderer_->AddViewProp(t);
    texts.push_back(t);
  }
  window_->Render();
  auto out = captureImage(window_);
  for (auto& t : texts) renderer_->RemoveViewProp(t);
  return out;
}

}  // namespace clogsim::render
