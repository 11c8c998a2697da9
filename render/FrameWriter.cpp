#include "FrameWriter.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "FlowView.h"
#include "HeadlessGL.h"
#include "ImageIO.h"
#include "MicroscopeView.h"
#include "RunFolder.h"
#include "core/Files.h"
#include "io/PvdIndex.h"

namespace clogsim::render {
namespace fs = std::filesystem;

FrameWriter::FrameWriter(const Config& config, int width, int height)
    : interval_(config.output.frameInterval),
      sampleInterval_(config.output.fieldSampleInterval),
      view_(config.output.frameView),
      width_(width),
      height_(height),
      lx_(static_cast<double>(config.box.lx)),
      ly_(static_cast<double>(config.box.ly)),
      secondsPerTime_(config.output.secondsPerTime),
      topSpeed_(1.25 * driving(config).maxVelocity),
      analysis_(Channel(config.box), config.colloids) {
  if (interval_ <= 0) throw std::invalid_argument("FrameWriter needs output.frame_interval > 0");
  if (view_ == FrameView::Flow) averager_ = std::make_unique<FieldAverager>(config);
}

FrameWriter::~FrameWriter() = default;

std::string FrameWriter::folderName() const {
  return view_ == FrameView::Flow ? "frames_flow" : "frames_microscope";
}

void FrameWriter::begin(const State& /*s*/, const std::string& dir, bool /*restarted*/) {
  // Frames already in the folder stay: a restart continues the series, and
  // the run passes the steps after its checkpoint again and redraws them.
  folder_ = (fs::path(dir) / folderName()).string();
  prepareOutputDirectory(folder_);
  context_ = std::make_unique<OffscreenContext>(width_, height_);
  // The flow view is made at the first frame, when its colour range is known.
  if (view_ == FrameView::Microscope)
    microscope_ = std::make_unique<MicroscopeView>(*context_, MicroscopeOptions{});
}

DiscSet FrameWriter::discsOf(const State& s, const DepositAnalysis& analysis) {
  const Colloids& c = s.colloids;
  DiscSet d;
  if (c.size() == 0) return d;
  const DepositSummary summary = analysis.analyse(c);
  for (std::size_t i = 0; i < c.size(); ++i)
    d.add(c.x[i], c.y[i], c.radius[i], static_cast<DiscState>(static_cast<int>(summary.state[i])));
  return d;
}

void FrameWriter::afterStep(const State& s) {
  const auto step = static_cast<std::int64_t>(s.step);
  const bool frame = step % interval_ == 0;
  if (averager_ && (step % sampleInterval_ == 0 || (frame && averager_->samples() == 0)))
    averager_->sample(s);
  if (frame) writeFrame(s);
}

void FrameWriter::writeFrame(const State& s) {
  context_->makeCurrent();
  const std::string label = timeLabel(s.time(), secondsPerTime_);
  vtkSmartPointer<vtkImageData> image;
  if (averager_) {
    const CellFields cells = averager_->average();
    averager_->reset();
    FlowField f;  // the view's axes: x along the capillary, y across it
    f.nx = cells.ny;
    f.ny = cells.nx;
    f.values.resize(cells.speed.size());
    for (int a = 0; a < f.nx; ++a)
      for (int b = 0; b < f.ny; ++b)
        f.values[static_cast<std::size_t>(a) + static_cast<std::size_t>(f.nx) * b] =
            cells.speed[static_cast<std::size_t>(b) + static_cast<std::size_t>(cells.nx) * a];
    if (!flow_) {
      // One colour range for the whole run, so a movie's colours mean the same
      // throughout: 0 .. 1.25 x the clean slit's centre-line velocity, or the
      // first frame's largest speed if that is more (a short average is noisy;
      // a restarted run takes the range of its own first frame).
      FlowViewOptions fo;
      fo.wallThickness = std::max(1.5, 0.04 * lx_);  // as clogsim render
      fo.valueMin = 0.0;
      fo.valueMax = std::max(topSpeed_, *std::max_element(f.values.begin(), f.values.end()));
      if (!(fo.valueMax > 0.0)) fo.valueMax = 1.0;
      flow_ = std::make_unique<FlowView>(*context_, fo);
    }
    image = flow_->render(f, discsOf(s, analysis_), label + "   step " + std::to_string(s.step));
  } else {
    image = microscope_->render(lx_, ly_, discsOf(s, analysis_), label);
  }
  const fs::path out = fs::path(folder_) / PvdIndex::fileName("frame", s.step, "png");
  writePng(image, out.string());
  std::error_code ec;
  const auto size = fs::file_size(out, ec);
  if (!ec) bytes_ += size;
}

void FrameWriter::save(NamedArrays& out) const {
  if (averager_) averager_->save(out, "frames.flow.");
}

void FrameWriter::restore(const NamedArrays& in) {
  // A restart that turned the flow frames on has no sums yet: start empty.
  if (averager_ && in.count("frames.flow.n")) averager_->restore(in, "frames.flow.");
}

}  // namespace clogsim::render
