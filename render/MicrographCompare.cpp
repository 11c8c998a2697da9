#include "MicrographCompare.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "HeadlessGL.h"
#include "ImageIO.h"
#include "LabelCanvas.h"
#include "PngFile.h"
#include "core/Files.h"
#include "vtkio/VtkMessages.h"

namespace clogsim::render {

GreyImage toGrey(vtkImageData* image) {
  if (!image) throw std::invalid_argument("toGrey: no image");
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (dims[0] < 1 || dims[1] < 1 || !scalars) throw std::invalid_argument("toGrey: empty image");
  double full = 0.0;
  switch (image->GetScalarType()) {
    case VTK_UNSIGNED_CHAR:
      full = 255.0;
      break;
    case VTK_UNSIGNED_SHORT:
      full = 65535.0;
      break;
    default:
      throw std::invalid_argument("toGrey: not an 8- or 16-bit image");
  }
  const int comps = scalars->GetNumberOfComponents();
  GreyImage g;
  g.width = dims[0];
  g.height = dims[1];
  const vtkIdType n = static_cast<vtkIdType>(g.width) * g.height;
  if (scalars->GetNumberOfTuples() < n)
    throw std::invalid_argument("toGrey: fewer pixels than the image's size");
  g.value.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i) {
    double v;
    if (comps >= 3)
      v = 0.299 * scalars->GetComponent(i, 0) + 0.587 * scalars->GetComponent(i, 1) +
          0.114 * scalars->GetComponent(i, 2);
    else
      v = scalars->GetComponent(i, 0);  // grey, or grey + alpha
    g.value[static_cast<std::size_t>(i)] = std::clamp(v / full, 0.0, 1.0);
  }
  return g;
}

namespace {

bool looksLikePng(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return true;
  char head[8] = {};
  std::ifstream(path, std::ios::binary).read(head, sizeof head);
  return std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0;
}

// PNG micrographs: checked and decoded by PngFile (8 or 16 bits, grey or colour kept).
GreyImage readPngMicrograph(const std::string& path) {
  const PngPixels px = decodePng(path, PngWanted::Native);
  vtkNew<vtkImageData> image;
  image->SetDimensions(px.width, px.height, 1);
  image->AllocateScalars(px.sixteenBit ? VTK_UNSIGNED_SHORT : VTK_UNSIGNED_CHAR, px.channels);
  std::memcpy(image->GetScalarPointer(), px.data.data(), px.data.size());
  return toGrey(image);
}

// VTK's readers report a damaged file (a truncated JPEG, ...) as an error or
// warning event of the reader; this keeps the first one's text. An observed
// event is not printed by VTK: with CLOGSIM_VTK_VERBOSE=1 it is passed on.
void keepMessage(vtkObject*, unsigned long event, void* clientData, void* callData) {
  auto* kept = static_cast<std::string*>(clientData);
  const char* text = static_cast<const char*>(callData);
  if (!text) return;
  if (kept->empty()) kept->assign(text);
  if (vtkmessages::isQuiet()) return;
  if (event == vtkCommand::ErrorEvent) vtkOutputWindow::GetInstance()->DisplayErrorText(text);
  else vtkOutputWindow::GetInstance()->DisplayWarningText(text);
}

// The reader's own words, on one line, without VTK's "file, line, class (0x...): " prefix.
std::string vtkReason(std::string text) {
  const auto colon = text.rfind("): ");
  if (colon != std::string::npos) text = text.substr(colon + 3);
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && (text.back() == ' ' || text.back() == '.')) text.pop_back();
  return text;
}

// Other formats through VTK's reader factory, the size checked before decoding.
GreyImage readVtkMicrograph(const std::string& path) {
  vtkNew<vtkImageReader2Factory> factory;
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(factory->CreateImageReader2(path.c_str()));
  if (!reader) throw IoError("'" + path + "' is not an image VTK can read (PNG, JPEG, TIFF, BMP, PNM)");
  std::string message;
  vtkNew<vtkCallbackCommand> keep;
  keep->SetCallback(keepMessage);
  keep->SetClientData(&message);
  reader->AddObserver(vtkCommand::ErrorEvent, keep);
  reader->AddObserver(vtkCommand::WarningEvent, keep);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  const int* e = reader->GetDataExtent();
  const double pixels = (e[1] - e[0] + 1.0) * (e[3] - e[2] + 1.0) * (e[5] - e[4] + 1.0);
  if (message.empty() && pixels > static_cast<double>(kMaxPngPixels))
    throw IoError("'" + path + "' is not a readable image: its header says " + std::to_string(e[1] - e[0] + 1) +
                  " x " + std::to_string(e[3] - e[2] + 1) + " pixels, more than the limit of " +
                  std::to_string(kMaxPngPixels / 1'000'000) + " megapixels");
  if (message.empty()) reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  if (img) img->GetDimensions(dims);
  if (!message.empty() || reader->GetErrorCode() != 0 || !img || dims[0] < 2 || dims[1] < 2 ||
      !img->GetPointData()->GetScalars())
    throw IoError("'" + path + "' could not be decoded as an image" +
                  (message.empty() ? "" : " (" + vtkReason(message) + ")"));
  if (dims[2] != 1) throw IoError("'" + path + "' is a 3-D image stack, not one micrograph");
  return toGrey(img);
}

}  // namespace

GreyImage readMicrograph(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) throw IoError("cannot read the micrograph '" + path + "': it is a folder");
  if (!fs::is_regular_file(path)) throw IoError("cannot read the micrograph '" + path + "': no such file");
  try {
    return looksLikePng(path) ? readPngMicrograph(path) : readVtkMicrograph(path);
  } catch (const std::invalid_argument&) {
    throw IoError("'" + path + "' has pixels of a type other than 8 or 16 bits");
  }
}

namespace {

// out[i] = max (or min) of in[i - r .. i + r], the ends ignored beyond the
// array: van Herk / Gil-Werman, O(1) per element whatever r.
void runningExtreme(const std::vector<double>& in, std::vector<double>& out, int r, bool takeMax) {
  const int n = static_cast<int>(in.size()), w = 2 * r + 1;
  const double pad =
      takeMax ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  const int m = ((n + 2 * r + w - 1) / w) * w;  // padded length, whole blocks
  std::vector<double> a(static_cast<std::size_t>(m), pad), g(a.size()), h(a.size());
  for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i + r)] = in[static_cast<std::size_t>(i)];
  auto pick = [takeMax](double x, double y) { return takeMax ? std::max(x, y) : std::min(x, y); };
  for (int b = 0; b < m; b += w) {
    g[static_cast<std::size_t>(b)] = a[static_cast<std::size_t>(b)];
    for (int i = b + 1; i < b + w; ++i)
      g[static_cast<std::size_t>(i)] =
          pick(g[static_cast<std::size_t>(i - 1)], a[static_cast<std::size_t>(i)]);
    h[static_cast<std::size_t>(b + w - 1)] = a[static_cast<std::size_t>(b + w - 1)];
    for (int i = b + w - 2; i >= b; --i)
      h[static_cast<std::size_t>(i)] =
          pick(h[static_cast<std::size_t>(i + 1)], a[static_cast<std::size_t>(i)]);
  }
  out.resize(in.size());
  for (int i = 0; i < n; ++i)  // the window [i, i + w - 1] of the padded array is centred on i
    out[static_cast<std::size_t>(i)] =
        pick(h[static_cast<std::size_t>(i)], g[static_cast<std::size_t>(i + w - 1)]);
}

// A square max (or min) filter of half-width r, separable.
GreyImage squareExtreme(const GreyImage& in, int r, bool takeMax) {
  GreyImage out = in;
  std::vector<double> line, result;
  for (int y = 0; y < in.height; ++y) {
    line.assign(out.value.begin() + static_cast<std::ptrdiff_t>(y) * in.width,
                out.value.begin() + static_cast<std::ptrdiff_t>(y + 1) * in.width);
    runningExtreme(line, result, r, takeMax);
    std::copy(result.begin(), result.end(), out.value.begin() + static_cast<std::ptrdiff_t>(y) * in.width);
  }
  line.resize(static_cast<std::size_t>(in.height));
  for (int x = 0; x < in.width; ++x) {
    for (int y = 0; y < in.height; ++y)
      line[static_cast<std::size_t>(y)] = out.value[static_cast<std::size_t>(x + in.width * y)];
    runningExtreme(line, result, r, takeMax);
    for (int y = 0; y < in.height; ++y)
      out.value[static_cast<std::size_t>(x + in.width * y)] = result[static_cast<std::size_t>(y)];
  }
  return out;
}

}  // namespace

GreyImage flatField(const GreyImage& image) {
  if (image.value.empty()) throw std::invalid_argument("flatField: empty image");
  const int r =
      std::max(7, std::min(image.width, image.height) / 8);  // window 2r+1: a quarter of the shorter side
  const GreyImage background = squareExtreme(squareExtreme(image, r, true), r, false);  // grey closing
  // Subtracted, not divided: a ratio would blow up the noise of dark regions
  // (the view's margins, a dim camera edge) into false coverage.
  GreyImage out = image;
  for (std::size_t i = 0; i < out.value.size(); ++i)
    out.value[i] = std::clamp(1.0 - (background.value[i] - image.value[i]), 0.0, 1.0);
  return out;
}

DarkFraction darkFraction(const GreyImage& raw) {
  if (raw.value.empty()) throw std::invalid_argument("darkFraction: empty image");
  const GreyImage image = flatField(raw);
  constexpr int kBins = 256;
  std::array<double, kBins> hist{};
  for (double v : image.value)
    hist[static_cast<std::size_t>(std::min(kBins - 1, static_cast<int>(v * kBins)))] += 1.0;
  const double total = static_cast<double>(image.value.size());
  double sumAll = 0.0;
  for (int b = 0; b < kBins; ++b) sumAll += (b + 0.5) * hist[static_cast<std::size_t>(b)];
  // Split between bin k-1 and k: class 0 = bins < k. Largest between-class variance.
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  int split = 1;
  for (int k = 1; k < kBins; ++k) {
    w0 += hist[static_cast<std::size_t>(k - 1)];
    sum0 += (k - 0.5) * hist[static_cast<std::size_t>(k - 1)];
    const double w1 = total - w0;
    if (w0 <= 0.0 || w1 <= 0.0) continue;
    const double m0 = sum0 / w0, m1 = (sumAll - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      split = k;
    }
  }
  DarkFraction d;
  d.threshold = static_cast<double>(split) / kBins;
  double n0 = 0.0, s0 = 0.0, s1 = 0.0;
  for (double v : image.value) {
    if (v < d.threshold) {
      n0 += 1.0;
      s0 += v;
    } else {
      s1 += v;
    }
  }
  d.darkMean = n0 > 0.0 ? s0 / n0 : 0.0;
  d.brightMean = n0 < total ? s1 / (total - n0) : 0.0;
  d.fraction = n0 / total;
  if (best <= 0.0 || n0 == 0.0 || d.brightMean - d.darkMean < kUniformContrast) {
    d.uniform = true;
    d.fraction = 0.0;
  }
  return d;
}

namespace {

// Bilinear sample of `g` at continuous pixel coordinates (pixel centres at integers).
double sample(const GreyImage& g, double x, double y) {
  x = std::clamp(x, 0.0, g.width - 1.0);
  y = std::clamp(y, 0.0, g.height - 1.0);
  const int x0 = std::min(static_cast<int>(x), g.width - 1), y0 = std::min(static_cast<int>(y), g.height - 1);
  const int x1 = std::min(x0 + 1, g.width - 1), y1 = std::min(y0 + 1, g.height - 1);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) {
    return g.value[static_cast<std::size_t>(i) + static_cast<std::size_t>(g.width) * j];
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) +
         fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

}  // namespace

vtkSmartPointer<vtkImageData> sideBySide(OffscreenContext& context, const GreyImage& left,
                                         const GreyImage& right, const SideBySideText& text) {
  if (left.value.empty() || right.value.empty()) throw std::invalid_argument("sideBySide: an empty image");
  const int w = context.width(), h = context.height();
  const int font = std::max(11, static_cast<int>(std::lround(h / 24.0)));
  const int top = 2 * font, bottom = 2 * font, gap = std::max(4, w / 80);
  const int panelW = (w - 3 * gap) / 2, panelH = h - top - bottom;
  if (panelW < 8 || panelH < 8) throw std::invalid_argument("sideBySide: the frame is too small");
  auto image = filledImage(w, h, 38);
  auto* px = static_cast<unsigned char*>(image->GetScalarPointer());
  std::vector<ImageLabel> labels;
  const GreyImage* images[2] = {&left, &right};
  const std::string* titles[2] = {&text.leftTitle, &text.rightTitle};
  const std::string* notes[2] = {&text.leftNote, &text.rightNote};
  for (int p = 0; p < 2; ++p) {
    const GreyImage& g = *images[p];
    const double scale =
        std::min(static_cast<double>(panelW) / g.width, static_cast<double>(panelH) / g.height);
    const int fw = std::max(1, static_cast<int>(std::lround(g.width * scale)));
    const int fh = std::max(1, static_cast<int>(std::lround(g.height * scale)));
    const int x0 = gap + p * (panelW + gap) + (panelW - fw) / 2, y0 = bottom + (panelH - fh) / 2;
    for (int j = 0; j < fh; ++j)
      for (int i = 0; i < fw; ++i) {
        const double v = sample(g, (i + 0.5) / scale - 0.5, (j + 0.5) / scale - 0.5);
        const auto c = static_cast<unsigned char>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
        unsigned char* q =
            px + 3 * (static_cast<std::size_t>(x0 + i) + static_cast<std::size_t>(w) * (y0 + j));
        q[0] = q[1] = q[2] = c;
      }
    const double cx = gap + p * (panelW + gap) + panelW / 2.0;
    ImageLabel t;
    t.text = *titles[p];
    t.x = cx;
    t.y = y0 + fh + font / 2.0;  // just above the picture (its baseline)
    t.top = false;
    t.align = ImageLabel::Align::Centre;
    t.fontSize = font;
    t.bold = true;
    t.colour = {0.95, 0.95, 0.95};
    labels.push_back(t);
    if (!notes[p]->empty()) {
      ImageLabel n = t;
      n.text = *notes[p];
      n.y = y0 - font / 2.0;  // just below the picture (its top)
      n.top = true;
      n.bold = false;
      labels.push_back(n);
    }
  }
  LabelCanvas canvas(context);
  return canvas.render(image, labels);
}

}  // namespace clogsim::render
