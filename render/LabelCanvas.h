#pragma once
// Text on a finished picture: the image views (microscope, montage) compute
// their pixels on the CPU and need only labels on top, drawn by VTK's
// FreeType text so they match the other views. The image is blitted 1:1
// (an image actor under a parallel camera fitted to it).
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class vtkImageActor;

namespace clogsim::render {

class OffscreenContext;

struct ImageLabel {
  enum class Align { Left, Centre, Right };
  std::string text;
  double x = 0.0, y = 0.0;  ///< pixels from the bottom-left corner: the anchor
  Align align = Align::Left;
  bool top = false;   ///< the anchor is the text's top (else its baseline / bottom)
  int fontSize = 20;  ///< pixels
  std::array<double, 3> colour{0.0, 0.0, 0.0};
  bool bold = false;
  /// A translucent box behind the text in the opposite grey, for labels over busy pixels.
  bool backdrop = false;
};

class LabelCanvas {
 public:
  explicit LabelCanvas(OffscreenContext& context);
  ~LabelCanvas();
  LabelCanvas(const LabelCanvas&) = delete;
  LabelCanvas& operator=(const LabelCanvas&) = delete;

  /// `image` (RGB unsigned char, the context's size) with `labels` on top.
  /// Throws std::invalid_argument for an image of another size.
  vtkSmartPointer<vtkImageData> render(vtkImageData* image, const std::vector<ImageLabel>& labels);

 private:
  OffscreenContext& context_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkImageActor> picture_;
};

}  // namespace clogsim::render
