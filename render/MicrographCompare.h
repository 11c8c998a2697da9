#pragma once
// A laboratory micrograph beside the simulation's microscope view
// (`clogsim compare-image`), with one coverage measure computed the same way
// on both:
//
//   dark fraction  the share of an image's pixels darker than its own Otsu
//                  threshold, after a flat-field correction:
//                  1. grey level g = luminance 0.299 R + 0.587 G + 0.114 B,
//                     scaled to 0..1;
//                  2. flat field: 1 - (b - g), the darkening below the
//                     background b subtracted from white; b is a grey closing
//                     (max filter, then min filter) over a square a quarter
//                     of the shorter side wide; this removes the vignette,
//                     uneven light and the glass walls (a uniform band is its
//                     own background), and keeps what is darker than its
//                     surroundings and smaller than the square: the discs and
//                     deposits, and also thin dark lines such as the
//                     capillary's inner surfaces (a dark region wider than
//                     half the square counts partly as background);
//                  3. the corrected levels in 256 bins are split where the
//                     between-class variance is largest (Otsu 1979), and the
//                     pixels strictly below the split are counted.
//                  Each image is thresholded on its own, so exposure and a
//                  moderate contrast change do not matter. An image whose two
//                  classes' mean levels differ by less than kUniformContrast has
//                  nothing dark on it: the fraction is 0 (Otsu would
//                  otherwise split the noise).
//
// The simulation is drawn at the micrograph's pixel size (at most 4096 on a
// side, keeping the aspect), without text or scale bar, so that both
// fractions refer to the same framing: crop the micrograph to the capillary
// and choose the simulation's window (--window-start / --window-length) to match.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace clogsim::render {

class OffscreenContext;

/// A grey picture, values 0 (black) .. 1 (white), row 0 at the bottom.
struct GreyImage {
  int width = 0, height = 0;
  std::vector<double> value;  ///< width * height, value[x + width * y]
};

/// Reads a PNG, JPEG (or other format VTK's reader factory knows: TIFF, BMP,
/// PNM), grey or colour, 8 or 16 bits; alpha is ignored. A PNG (by its name
/// or its signature) is checked and decoded by PngFile.h; the other formats
/// by VTK, their header's size checked against kMaxPngPixels before
/// decoding, any error or warning of VTK's reader refusing the file.
/// Throws IoError naming the file when it is missing or not a readable image.
GreyImage readMicrograph(const std::string& path);

/// The luminance of an RGB(A) or grey unsigned char / unsigned short image.
/// Throws std::invalid_argument for other scalar types or an empty image.
GreyImage toGrey(vtkImageData* image);

inline constexpr double kUniformContrast = 0.1;

struct DarkFraction {
  double threshold = 0.0;                   ///< flat-field corrected level of the split, 0..1
  double fraction = 0.0;                    ///< pixels below it / all pixels
  double darkMean = 0.0, brightMean = 0.0;  ///< mean grey of the two classes
  bool uniform = false;                     ///< the classes differ by < kUniformContrast: fraction set to 0
};

/// 1 - (background - image), the background a grey closing (see above), clamped to 0..1.
GreyImage flatField(const GreyImage& image);

/// Otsu's threshold of flatField(image) and the fraction of its pixels below it.
/// Throws std::invalid_argument for an empty image.
DarkFraction darkFraction(const GreyImage& image);

struct SideBySideText {
  std::string leftTitle = "experiment";   ///< above the left panel
  std::string rightTitle = "simulation";  ///< above the right panel
  std::string leftNote, rightNote;        ///< below each panel (the measure)
};

/// `left` and `right` each fitted (bilinear, aspect kept) into one half of
/// the context's frame, titles above, notes below, on a dark grey ground.
/// Returns RGB of the context's size.
vtkSmartPointer<vtkImageData> sideBySide(OffscreenContext& context, const GreyImage& left,
                                         const GreyImage& right, const SideBySideText& text);

}  // namespace clogsim::render
