#pragma once
// The microscope view: the capillary as a brightfield (transmitted-light)
// micrograph, to set beside the experiment's images.
//
// The picture is computed on the CPU, on the output pixel grid:
//   * every disc is a soft-edged absorber: its optical density at distance r
//     from its centre is  OD(r) = D c(r) (1 - 0.45 exp(-(r / 0.4 R)^2)),
//     c(r) = clamp((R - r)/e + 1/2, 0, 1) with an edge width e (at least a
//     pixel), the dip in the middle being the bright spot a refracting
//     sphere shows in focus; discs on the wall or in a deposit absorb
//     `depositFactor` times more (compacted aggregate); overlapping discs add;
//   * the glass walls are a uniform OD band beyond x = 0 and x = Lx, with a
//     darker line at each inner surface;
//   * transmittance T = exp(-sum OD) (Beer-Lambert), blurred by a Gaussian of
//     `defocus` (vtkImageGaussianSmooth): the objective's depth of field;
//   * I = I0 T v(r) + grain: a radial vignette v = 1 - vignette (r/r_max)^2
//     and optional grain, seeded and counter-based (the same picture every
//     time, whatever the thread count); grey scale.
// Lengths on screen follow umPerA0 (default 2 um per a0: the study's
// colloid radius 3 um = sigma_cc/2 = 1.5 a0), shown by a scale bar, with the
// time stamp in the top-left corner. Axes as in FlowView: screen x = along
// the capillary (simulation y, flow to the right), screen y = across it.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "DiscSet.h"
#include "LabelCanvas.h"

namespace clogsim::render {

class OffscreenContext;
class LabelCanvas;

struct MicroscopeOptions {
  double umPerA0 = 2.0;          ///< micrometres per a0 (R = 3 um = 1.5 a0)
  double windowStart = 0.0;      ///< a0: position along the capillary at the field's left edge
  double windowLength = 0.0;     ///< a0: length of capillary in the field; 0 = all of it
  double pixelsPerA0 = 0.0;      ///< the scale, when set (> 0; the field must fit); 0 = fitted to the picture
  double defocus = 0.35;         ///< a0: standard deviation of the Gaussian blur
  double discDensity = 1.2;      ///< OD through a free disc (off its bright centre)
  double depositFactor = 1.35;   ///< OD multiplier for discs on the wall or in a deposit
  double edgeWidth = 0.25;       ///< a0: width of a disc's soft edge
  double glassDensity = 0.09;    ///< OD of the wall glass
  double surfaceDensity = 0.35;  ///< extra OD of the line at each inner wall surface
  double brightness = 0.94;      ///< I0, of full scale
  double vignette = 0.28;        ///< darkening at the corners, of I0
  double grain = 0.0;            ///< standard deviation of the grain, of full scale (0 = none)
  std::uint64_t grainSeed = 1;
  double scaleBarUm = 0.0;  ///< um; 0 = a round length near a fifth of the field
  bool scaleBar = true;
};

/// A micrograph without its text: the pixels, and where the labels go.
struct Micrograph {
  vtkSmartPointer<vtkImageData> image;  ///< RGB grey, width x height
  double pixelsPerA0 = 0.0;
  int fieldX0 = 0, fieldWidth = 0;          ///< pixel columns showing the capillary window
  double scaleBarUm = 0.0;                  ///< 0: no bar drawn
  double barLabelX = 0.0, barLabelY = 0.0;  ///< pixels: the bar label's bottom-right corner, left of the bar
};

/// The pixels of a micrograph of `discs` in a capillary of lx x ly a0.
/// Throws std::invalid_argument for a non-positive box, size or scale, or a bad window.
Micrograph micrograph(double lx, double ly, const DiscSet& discs, const MicroscopeOptions& options, int width,
                      int height);

// The pieces micrograph() is made of, shared with the 3-D slot's view
// (SlotMicroscope.h): where the capillary lies on the pixels, the glass,
// the field stop and blur, and the grey picture with its vignette, grain and bar.

/// Where the capillary window lies on a width x height picture.
struct MicrographFrame {
  int width = 0, height = 0;
  double pixelsPerA0 = 0.0;
  double windowStart = 0.0, windowLength = 0.0;  ///< a0 along the capillary
  double fieldX0 = 0.0, fieldWidth = 0.0;        ///< pixels: the window's columns
  double channelY0 = 0.0;                        ///< pixel row of x = 0
};

/// The frame of a capillary of lx x ly a0 (std::invalid_argument as micrograph()).
MicrographFrame micrographFrame(double lx, double ly, const MicroscopeOptions& options, int width, int height);

/// Optical density of the wall glass and its inner-surface lines, per pixel (row-major).
std::vector<double> glassDensity(const MicrographFrame& frame, double lx, const MicroscopeOptions& options);

/// exp(-od) in the window, the nearly dark field stop outside it, blurred by
/// a Gaussian of options.defocus (a0), per pixel.
std::vector<double> fieldTransmittance(const std::vector<double>& od, const MicrographFrame& frame,
                                       const MicroscopeOptions& options);

/// The grey picture I = I0 T v + grain of the transmitted fraction T (one per
/// pixel), with the scale bar when options.scaleBar.
Micrograph finishMicrograph(const std::vector<double>& transmitted, const MicrographFrame& frame,
                            const MicroscopeOptions& options);

/// "20 um": the scale bar's label (micro sign in UTF-8).
std::string micrometres(double um);

/// The scale bar's label of micrograph `m` drawn with its top-left corner at
/// pixel (x0, y0) of a larger image (a montage, a grid of runs).
ImageLabel scaleBarLabel(const Micrograph& m, int x0, int y0, int fontSize);

class MicroscopeView {
 public:
  MicroscopeView(OffscreenContext& context, const MicroscopeOptions& options = {});
  ~MicroscopeView();
  MicroscopeView(const MicroscopeView&) = delete;
  MicroscopeView& operator=(const MicroscopeView&) = delete;

  /// The micrograph with its scale bar and `timeStamp` (top left), the context's size.
  vtkSmartPointer<vtkImageData> render(double lx, double ly, const DiscSet& discs,
                                       const std::string& timeStamp);
  /// A micrograph made elsewhere (e.g. slotMicrograph) with its scale bar and `timeStamp`.
  vtkSmartPointer<vtkImageData> render(const Micrograph& micrograph, const std::string& timeStamp);

  const MicroscopeOptions& options() const { return options_; }

 private:
  OffscreenContext& context_;
  MicroscopeOptions options_;
  std::unique_ptr<LabelCanvas> canvas_;
};

}  // namespace clogsim::render
