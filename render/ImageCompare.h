#pragma once
// Image regression checks with vtkImageDifference, the comparison VTK's own
// regression tests use.
//
// What VTK 9.2's vtkImageDifference computes: for every pixel (a 2-pixel
// border excepted) it looks in the other image for a match, trying pixels up
// to 2 away (AllowShift) and 3x3 averages (Averaging), and stops at the first
// candidate whose every channel differs by less than the tolerance; it does
// this both ways (image to baseline and back) and keeps the worse. The
// pixel's error is each channel's remaining difference minus the tolerance
// (never below 0), summed over R, G, B and divided by 3 * 255.
// `error` below is the sum of those over all pixels: one pixel turned from
// black to white adds 0.94 with the default tolerance, so it counts roughly
// "pixels that are really wrong", and grows with the image size.
//
// The tolerance absorbs rounding and antialiasing differences between
// drivers. vtkImageDifference's own default is 105 per channel; we default to
// 16 because our frames always come from the same software rasteriser
// (llvmpipe) and a colour-map change smaller than 105 should be caught.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <string>

namespace clogsim::render {

struct ImageComparison {
  bool sameSize = false;  ///< false: both errors are +infinity
  double error = 0.0;     ///< vtkImageDifference's thresholded error, about "wrong pixels" (see above)
  /// The sum before the tolerance is subtracted. Not a distance: because the
  /// search stops at the first match within tolerance it is not 0 even for
  /// identical images when shifts are allowed. For diagnostics only.
  double rawError = 0.0;
  /// The verdict for a regression test: same size and error <= maxError.
  bool within(double maxError) const { return sameSize && error <= maxError; }
};

/// Per-channel tolerance, 0-255 (see above for why not VTK's 105).
inline constexpr int kDefaultChannelTolerance = 16;

/// Compares two RGB unsigned-char images (of different sizes: never within any error).
ImageComparison compareImages(vtkImageData* image, vtkImageData* baseline,
                              int channelTolerance = kDefaultChannelTolerance);

/// A picture of where two same-sized images differ: each channel's
/// difference beyond the tolerance (after the same shift search), brightened
/// four times so that small errors show. Null when the sizes differ.
vtkSmartPointer<vtkImageData> differenceImage(vtkImageData* image, vtkImageData* baseline,
                                              int channelTolerance = kDefaultChannelTolerance);

/// The same for two PNG files (alpha is ignored). Throws clogsim::IoError if one cannot be read.
ImageComparison comparePngFiles(const std::string& image, const std::string& baseline,
                                int channelTolerance = kDefaultChannelTolerance);

}  // namespace clogsim::render
