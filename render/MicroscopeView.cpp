#include "MicroscopeView.h"

#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkImageGaussianSmooth.h>
#include <vtkNew.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "HeadlessGL.h"
#include "LabelCanvas.h"

namespace clogsim::render {
namespace {

// Counter-based noise: a splitmix64 hash of (seed, pixel), so grain is the
// same for a given seed whatever order the pixels are visited in.
double uniform01(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + index + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

// Sum of three uniforms, rescaled: close enough to a unit Gaussian for grain.
double grainNoise(std::uint64_t seed, std::uint64_t pixel) {
  const double s =
      uniform01(seed, 3 * pixel) + uniform01(seed, 3 * pixel + 1) + uniform01(seed, 3 * pixel + 2);
  return (s - 1.5) * 2.0;  // variance 3/12 * 4 = 1
}

// 1, 2 or 5 times a power of ten, the closest to `target`.
double roundLength(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  double best = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::fabs(std::log(m * p / target)) < std::fabs(std::log(best / target))) best = m * p;
  return best;
}

// Every disc's optical density (and that of its periodic images along y) added into `od`.
void addDiscs(std::vector<double>& od, const MicrographFrame& f, double ly, const DiscSet& discs,
              const MicroscopeOptions& o) {
  const int width = f.width, height = f.height;
  const double s = f.pixelsPerA0, y0 = f.windowStart;
  const double edge = std::max(o.edgeWidth, 0.8 / s);
  for (std::size_t i = 0; i < discs.size(); ++i) {
    const double r = discs.radius[i];
    const bool stuck = discs.state[i] == 1 || discs.state[i] == 2;
    const double density = o.discDensity * (stuck ? o.depositFactor : 1.0);
    for (double shift : {-ly, 0.0, ly}) {
      const double cy = discs.y[i] + shift;  // along: screen x
      const double cxp = f.fieldX0 + (cy - y0) * s, cyp = f.channelY0 + discs.x[i] * s;
      const double reach = (r + edge) * s + 1.0;
      const int i0 = std::max(0, static_cast<int>(std::floor(cxp - reach)));
      const int i1 = std::min(width - 1, static_cast<int>(std::ceil(cxp + reach)));
      const int j0 = std::max(0, static_cast<int>(std::floor(cyp - reach)));
      const int j1 = std::min(height - 1, static_cast<int>(std::ceil(cyp + reach)));
      for (int py = j0; py <= j1; ++py) {
        for (int px = i0; px <= i1; ++px) {
          const double dx = (px + 0.5 - cxp) / s, dy = (py + 0.5 - cyp) / s;
          const double rr = std::sqrt(dx * dx + dy * dy);
          const double cover = std::clamp((r - rr) / edge + 0.5, 0.0, 1.0);
          if (cover <= 0.0) continue;
          const double q = rr / (0.4 * r);
          od[static_cast<std::size_t>(py) * width + px] += density * cover * (1.0 - 0.45 * std::exp(-q * q));
        }
      }
    }
  }
}

// Scale bar: a dark bar on the pale glass in the bottom-right of the field.
void drawScaleBar(Micrograph& m, const MicrographFrame& f, const MicroscopeOptions& o, unsigned char* out) {
  const int width = f.width, height = f.height;
  const double fieldUm = f.windowLength * o.umPerA0;
  m.scaleBarUm = o.scaleBarUm > 0.0 ? o.scaleBarUm : roundLength(0.2 * fieldUm);
  const int barPx = static_cast<int>(std::lround(m.scaleBarUm / o.umPerA0 * f.pixelsPerA0));
  const int thick = std::max(3, height / 80);
  const int margin = std::max(6, height / 25);
  const int xr = static_cast<int>(f.fieldX0 + f.fieldWidth) - margin, xl = xr - barPx;
  const int yb = margin;
  for (int py = yb; py < yb + thick && py < height; ++py)
    for (int px = std::max(0, xl); px < xr && px < width; ++px) {
      const std::size_t k = static_cast<std::size_t>(py) * width + px;
      out[3 * k] = out[3 * k + 1] = out[3 * k + 2] = 20;
    }
  // The label left of the bar, on its baseline: both stay in the glass strip under the channel.
  m.barLabelX = xl - std::max(4, height / 60);
  m.barLabelY = yb - std::max(1, height / 240);
}

}  // namespace

std::string micrometres(double um) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g \xC2\xB5m", um);
  return buf;
}

ImageLabel scaleBarLabel(const Micrograph& m, int x0, int y0, int fontSize) {
  ImageLabel bar;
  bar.text = micrometres(m.scaleBarUm);
  bar.x = x0 + m.barLabelX;
  bar.y = y0 + m.barLabelY;
  bar.align = ImageLabel::Align::Right;
  bar.fontSize = fontSize;
  bar.colour = {0.05, 0.05, 0.05};
  bar.backdrop = true;
  return bar;
}

MicrographFrame micrographFrame(double lx, double ly, const MicroscopeOptions& o, int width, int height) {
  if (!(lx > 0.0) || !(ly > 0.0))
    throw std::invalid_argument("micrograph: the capillary must be > 0 a0 each way");
  if (width < 8 || height < 8) throw std::invalid_argument("micrograph: image too small");
  if (!(o.umPerA0 > 0.0)) throw std::invalid_argument("micrograph: micrometres per a0 must be > 0");
  MicrographFrame f;
  f.width = width;
  f.height = height;
  f.windowLength = o.windowLength > 0.0 ? o.windowLength : ly;
  if (f.windowLength > ly + 1e-9)
    throw std::invalid_argument("micrograph: a window of " + std::to_string(f.windowLength) +
                                " a0 is longer than the capillary (" + std::to_string(ly) + " a0)");
  f.windowStart = o.windowStart;
  // The window fills the width unless the channel and a little glass either
  // side would not fit the height; the glass then fills the rest vertically.
  f.pixelsPerA0 = std::min(width / f.windowLength, height / (1.3 * lx));
  if (o.pixelsPerA0 > 0.0) {  // a scale set from outside (runs compared at one scale)
    if (o.pixelsPerA0 > f.pixelsPerA0 * (1.0 + 1e-9))
      throw std::invalid_argument("micrograph: at " + std::to_string(o.pixelsPerA0) +
                                  " pixels per a0 the window does not fit the picture");
    f.pixelsPerA0 = o.pixelsPerA0;
  }
  f.fieldWidth = f.windowLength * f.pixelsPerA0;
  f.fieldX0 = 0.5 * (width - f.fieldWidth);
  f.channelY0 = 0.5 * (height - lx * f.pixelsPerA0);
  return f;
}

std::vector<double> glassDensity(const MicrographFrame& f, double lx, const MicroscopeOptions& o) {
  const int width = f.width, height = f.height;
  const double s = f.pixelsPerA0;
  std::vector<double> od(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0);
  const double line = std::max(0.25, 0.9 / s);  // a0: the inner-surface line, at least ~a pixel
  for (int py = 0; py < height; ++py) {
    const double x = (py + 0.5 - f.channelY0) / s;
    double d = 0.0;
    if (x < 0.0 || x > lx) d += o.glassDensity;
    if (std::fabs(x) < line || std::fabs(x - lx) < line) d += o.surfaceDensity;
    for (int px = 0; px < width; ++px) od[static_cast<std::size_t>(py) * width + px] = d;
  }
  return od;
}

std::vector<double> fieldTransmittance(const std::vector<double>& od, const MicrographFrame& f,
                                       const MicroscopeOptions& o) {
  const int width = f.width, height = f.height;
  // Transmittance, with the field stop (outside the window) nearly dark.
  vtkNew<vtkImageData> t;
  t->SetDimensions(width, height, 1);
  t->AllocateScalars(VTK_DOUBLE, 1);
  auto* tp = static_cast<double*>(t->GetScalarPointer());
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const std::size_t k = static_cast<std::size_t>(py) * width + px;
      const bool inField = px + 0.5 >= f.fieldX0 && px + 0.5 <= f.fieldX0 + f.fieldWidth;
      tp[k] = inField ? std::exp(-od[k]) : 0.10;
    }
  vtkSmartPointer<vtkImageData> blurred = t;
  const double sigma = o.defocus * f.pixelsPerA0;  // pixels
  if (sigma > 0.3) {
    vtkNew<vtkImageGaussianSmooth> blur;
    blur->SetInputData(t);
    blur->SetDimensionality(2);
    blur->SetStandardDeviations(sigma, sigma, 0.0);
    blur->SetRadiusFactors(3.0, 3.0, 0.0);
    blur->Update();
    blurred = blur->GetOutput();
  }
  const auto* bp = static_cast<const double*>(blurred->GetScalarPointer());
  return std::vector<double>(bp, bp + static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
}

Micrograph finishMicrograph(const std::vector<double>& transmitted, const MicrographFrame& f,
                            const MicroscopeOptions& o) {
  const int width = f.width, height = f.height;
  Micrograph m;
  m.pixelsPerA0 = f.pixelsPerA0;
  m.fieldX0 = static_cast<int>(std::lround(f.fieldX0));
  m.fieldWidth = static_cast<int>(std::lround(f.fieldWidth));
  m.image = vtkSmartPointer<vtkImageData>::New();
  m.image->SetDimensions(width, height, 1);
  m.image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(m.image->GetScalarPointer());
  const double hx = 0.5 * width, hy = 0.5 * height;
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const std::size_t k = static_cast<std::size_t>(py) * width + px;
      const double u = (px + 0.5 - hx) / hx, v = (py + 0.5 - hy) / hy;
      double value = o.brightness * transmitted[k] * (1.0 - o.vignette * 0.5 * (u * u + v * v));
      if (o.grain > 0.0) value += o.grain * grainNoise(o.grainSeed, k);
      const auto g = static_cast<unsigned char>(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
      out[3 * k] = out[3 * k + 1] = out[3 * k + 2] = g;
    }
  if (o.scaleBar) drawScaleBar(m, f, o, out);
  return m;
}

Micrograph micrograph(double lx, double ly, const DiscSet& discs, const MicroscopeOptions& o, int width,
                      int height) {
  discs.check();
  const MicrographFrame f = micrographFrame(lx, ly, o, width, height);
  std::vector<double> od = glassDensity(f, lx, o);
  addDiscs(od, f, ly, discs, o);
  return finishMicrograph(fieldTransmittance(od, f, o), f, o);
}

MicroscopeView::MicroscopeView(OffscreenContext& context, const MicroscopeOptions& options)
    : context_(context), options_(options), canvas_(std::make_unique<LabelCanvas>(context)) {}

MicroscopeView::~MicroscopeView() = default;

vtkSmartPointer<vtkImageData> MicroscopeView::render(double lx, double ly, const DiscSet& discs,
                                                     const std::string& timeStamp) {
  return render(micrograph(lx, ly, discs, options_, context_.width(), context_.height()), timeStamp);
}

vtkSmartPointer<vtkImageData> MicroscopeView::render(const Micrograph& m, const std::string& timeStamp) {
  const int h = context_.height();
  const int font = std::max(12, static_cast<int>(std::lround(h / 18.0)));
  std::vector<ImageLabel> labels;
  if (m.scaleBarUm > 0.0) {
    ImageLabel bar;
    bar.text = micrometres(m.scaleBarUm);
    bar.x = m.barLabelX;
    bar.y = m.barLabelY;
    bar.align = ImageLabel::Align::Right;
    bar.fontSize = font;
    bar.colour = {0.05, 0.05, 0.05};
    labels.push_back(bar);
  }
  if (!timeStamp.empty()) {
    ImageLabel t;
    t.text = timeStamp;
    t.x = m.fieldX0 + std::max(6, h / 30);
    t.y = h - std::max(6, h / 30);
    t.top = true;
    t.fontSize = font;
    t.colour = {0.05, 0.05, 0.05};
    labels.push_back(t);
  }
  return canvas_->render(m.image, labels);
}

}  // namespace clogsim::render
