#include "ImageCompare.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "ImageIO.h"

namespace clogsim::render {

namespace {
// vtkImageDifference as both the comparison and the difference image use it:
// per-channel tolerance, a search over shifts of up to 2 pixels, averaging.
vtkSmartPointer<vtkImageDifference> runDifference(vtkImageData* image, vtkImageData* baseline, int channelTolerance) {
  auto difference = vtkSmartPointer<vtkImageDifference>::New();
  difference->SetInputData(image);
  difference->SetImageData(baseline);
  difference->SetThreshold(channelTolerance);
  difference->AllowShiftOn();
  difference->AveragingOn();
  difference->Update();
  return difference;
}
}  // namespace

ImageComparison compareImages(vtkImageData* image, vtkImageData* baseline, int channelTolerance) {
  if (!image || !baseline) throw std::invalid_argument("compareImages: null image");
  for (vtkImageData* im : {image, baseline}) {
    if (im->GetScalarType() != VTK_UNSIGNED_CHAR || im->GetNumberOfScalarComponents() != 3) {
      throw std::invalid_argument("compareImages: images must be unsigned char RGB");
    }
  }
  ImageComparison result;
  int a[3], b[3];
  image->GetDimensions(a);
  baseline->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) {
    result.error = result.rawError = std::numeric_limits<double>::infinity();
    return result;
  }
  result.sameSize = true;
  // Byte-identical frames (the usual case on one driver) need no search;
  // vtkImageDifference takes about half a second for a 1280x720 frame.
  const std::size_t bytes = static_cast<std::size_t>(a[0]) * a[1] * a[2] * 3;
  if (std::memcmp(image->GetScalarPointer(), baseline->GetScalarPointer(), bytes) == 0) return result;
  const vtkSmartPointer<vtkImageDifference> difference = runDifference(image, baseline, channelTolerance);
  result.error = difference->GetThresholdedError();
  result.rawError = difference->GetError();
  return result;
}

vtkSmartPointer<vtkImageData> differenceImage(vtkImageData* image, vtkImageData* baseline, int channelTolerance) {
  int a[3], b[3];
  image->GetDimensions(a);
  baseline->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) return nullptr;
  const vtkSmartPointer<vtkImageDifference> difference = runDifference(image, baseline, channelTolerance);
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(difference->GetOutput());
  // vtkImageDifference leaves a 2-pixel border and may return a smaller
  // extent; the output's own dimensions are what we brighten.
  if (out->GetScalarType() == VTK_UNSIGNED_CHAR) {
    auto* p = static_cast<unsigned char*>(out->GetScalarPointer());
    const vtkIdType n = out->GetNumberOfPoints() * out->GetNumberOfScalarComponents();
    for (vtkIdType i = 0; i < n; ++i) p[i] = static_cast<unsigned char>(std::min(255, 4 * p[i]));
  }
  return out;
}

ImageComparison comparePngFiles(const std::string& image, const std::string& baseline, int channelTolerance) {
  return compareImages(readPng(image), readPng(baseline), channelTolerance);
}

}  // namespace clogsim::render
