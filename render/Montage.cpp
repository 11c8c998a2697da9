#include "Montage.h"

#include <vtkImageData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "HeadlessGL.h"
#include "ImageIO.h"
#include "LabelCanvas.h"

namespace clogsim::render {

MontageLayout montageLayout(int frames, double length, double lx, int width, int height, int titleHeight,
                            int gap) {
  MontageLayout best;
  double bestScale = -1.0;
  for (int cols = 1; cols <= frames; ++cols) {
    const int rows = (frames + cols - 1) / cols;
    const int tw = (width - gap * (cols + 1)) / cols;
    const int th = (height - titleHeight - gap * (rows + 1)) / rows;
    if (tw < 8 || th < 8) continue;
    const double scale = std::min(tw / length, th / (1.3 * lx));  // as micrograph() fits it
    if (scale > bestScale * 1.0001) {
      bestScale = scale;
      // Tiles no wider than the window at that scale: no dark field stop beside it.
      best = {cols, rows, std::min(tw, static_cast<int>(std::floor(length * scale))), th};
    }
  }
  if (bestScale < 0.0)
    throw std::invalid_argument("montage: " + std::to_string(frames) + " tiles do not fit the image");
  return best;
}

namespace {

// Copies a tile's RGB pixels into the picture at column x0, row y0 (rows from the bottom).
void pasteTile(const Micrograph& m, int tileWidth, int tileHeight, unsigned char* out, int width, int x0, int y0) {
  const auto* src = static_cast<const unsigned char*>(m.image->GetScalarPointer());
  for (int py = 0; py < tileHeight; ++py)
    std::copy(src + 3 * static_cast<std::size_t>(py) * tileWidth, src + 3 * static_cast<std::size_t>(py + 1) * tileWidth,
              out + 3 * (static_cast<std::size_t>(y0 + py) * width + x0));
}

// A tile's label at its top-left, dark on a backdrop (tiles are small: it may sit on a wall line or a disc).
ImageLabel tileLabel(const std::string& text, double x, double yTop, int font) {
  ImageLabel l;
  l.text = text;
  l.x = x + std::max(4, font / 3);
  l.y = yTop - std::max(3, font / 4);
  l.top = true;
  l.fontSize = font;
  l.colour = {0.05, 0.05, 0.05};
  l.backdrop = true;
  return l;
}

// The picture's title, centred at the top in light grey.
ImageLabel titleLabel(const std::string& text, int w, int h, int font) {
  ImageLabel t;
  t.text = text;
  t.x = w / 2.0;
  t.align = ImageLabel::Align::Centre;
  t.y = h - std::max(3, h / 80);
  t.top = true;
  t.fontSize = font;
  t.colour = {0.92, 0.92, 0.92};
  return t;
}

}  // namespace

vtkSmartPointer<vtkImageData> renderMontage(OffscreenContext& context, double lx, double ly,
                                            const std::vector<MontageFrame>& frames,
                                            const MontageOptions& options) {
  if (frames.empty()) throw std::invalid_argument("montage: no frames");
  const int w = context.width(), h = context.height();
  const int font = std::max(11, static_cast<int>(std::lround(h / 22.0)));
  const int titleHeight = font + std::max(6, h / 40);
  const int gap = std::max(2, h / 120);
  const MicroscopeOptions& mo = options.microscope;
  const double length = mo.windowLength > 0.0 ? mo.windowLength : ly;
  const MontageLayout lay =
      montageLayout(static_cast<int>(frames.size()), length, lx, w, h, titleHeight, gap);

  auto image = filledImage(w, h, 30);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());

  std::vector<ImageLabel> labels;
  const int tileFont = std::max(10, std::min(font, lay.tileHeight / 6));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const int col = static_cast<int>(f) % lay.columns, row = static_cast<int>(f) / lay.columns;
    const int gridWidth = lay.columns * lay.tileWidth + (lay.columns - 1) * gap;
    const int x0 = (w - gridWidth) / 2 + col * (lay.tileWidth + gap);
    const int yTop = h - titleHeight - gap - row * (lay.tileHeight + gap);  // rows from the top
    const int y0 = yTop - lay.tileHeight;
    MicroscopeOptions tileOptions = mo;
    tileOptions.scaleBar = f + 1 == frames.size();  // one bar, on the last tile
    const Micrograph m = micrograph(lx, ly, frames[f].discs, tileOptions, lay.tileWidth, lay.tileHeight);
    pasteTile(m, lay.tileWidth, lay.tileHeight, out, w, x0, y0);
    labels.push_back(tileLabel(frames[f].label, x0 + m.fieldX0, yTop, tileFont));
    if (m.scaleBarUm > 0.0) {
      labels.push_back(scaleBarLabel(m, x0, y0, tileFont));
    }
  }
  std::string title = options.title;
  if (title.empty()) {
    char buf[160];
    const double y0 = mo.windowStart, y1 = mo.windowStart + length;
    std::snprintf(buf, sizeof buf, "capillary at y = %g - %g a0 (%g - %g \xC2\xB5m), flow -->", y0, y1,
                  y0 * mo.umPerA0, y1 * mo.umPerA0);
    title = buf;
  }
  labels.push_back(titleLabel(title, w, h, font));
  LabelCanvas canvas(context);
  return canvas.render(image, labels);
}

namespace {
struct ComparisonLayout {
  int font, titleHeight, gap, tileHeight;
};
ComparisonLayout comparisonLayout(int h, int n) {
  ComparisonLayout l;
  l.font = std::max(11, static_cast<int>(std::lround(h / 24.0)));
  l.titleHeight = l.font + std::max(6, h / 40);
  l.gap = std::max(2, h / 120);
  l.tileHeight = (h - l.titleHeight - (n + 1) * l.gap) / std::max(1, n);
  return l;
}
}  // namespace

int comparisonTileHeight(int height, int tiles) { return comparisonLayout(height, tiles).tileHeight; }

vtkSmartPointer<vtkImageData> renderComparison(OffscreenContext& context, const std::vector<ComparisonTile>& tiles,
                                               const std::string& title) {
  if (tiles.empty()) throw std::invalid_argument("comparison: no runs");
  const int w = context.width(), h = context.height();
  const int n = static_cast<int>(tiles.size());
  const ComparisonLayout lay = comparisonLayout(h, n);
  const int font = lay.font, titleHeight = lay.titleHeight, gap = lay.gap, tileHeight = lay.tileHeight;
  if (tileHeight < 16) throw std::invalid_argument("comparison: the picture is too small for " + std::to_string(n) + " runs");
  auto image = filledImage(w, h, 30);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  std::vector<ImageLabel> labels;
  const int tileFont = std::max(10, std::min(3 * font / 4, tileHeight / 8));
  for (int t = 0; t < n; ++t) {
    const int yTop = h - titleHeight - gap - t * (tileHeight + gap), y0 = yTop - tileHeight;
    const Micrograph m = tiles[static_cast<std::size_t>(t)].draw(w, tileHeight);
    pasteTile(m, w, tileHeight, out, w, 0, y0);
    labels.push_back(tileLabel(tiles[static_cast<std::size_t>(t)].label, m.fieldX0, yTop, tileFont));
    if (m.scaleBarUm > 0.0) labels.push_back(scaleBarLabel(m, 0, y0, tileFont));
  }
  labels.push_back(titleLabel(title, w, h, font));
  LabelCanvas canvas(context);
  return canvas.render(image, labels);
}

}  // namespace clogsim::render
