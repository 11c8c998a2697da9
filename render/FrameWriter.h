#pragma once
// Frames rendered during a run (output.frame_interval > 0): every
// output.frame_interval steps the live state is drawn with the view of
// output.frame_view and written to <run>/frames_<view>/frame_<step>.png, the
// same names `clogsim render RUN_DIR --view V --all` writes, so
// `clogsim movie RUN_DIR/frames_<view>` encodes them.
//
//   microscope  the discs of the step (positions and radii of the state,
//               deposit state from DepositAnalysis as in the colloid .vtu),
//               with the options `clogsim render` uses by default: a frame
//               of a step that is also in colloids.pvd is the same picture
//               as `clogsim render RUN_DIR --view microscope --step N`;
//   flow        the solvent speed averaged by its own FieldAverager over the
//               samples taken every output.field_sample_interval steps since
//               the previous frame (at least the frame's own step), on one
//               colour range for the run: 0 .. the larger of 1.25 x the clean
//               slit's centre-line velocity and the first frame's largest
//               speed (the render command scales to the largest speed of all
//               saved steps, which a running simulation cannot know yet).
//
// The hook reads the state and never changes it. A restarted run keeps the
// frames already written and continues (frames after the checkpoint's step
// are drawn again, as the run passes them). The off-screen context is
// created at begin(), so a run that cannot render stops before its first step.
#include <cstdint>
#include <memory>
#include <string>

#include "DiscSet.h"
#include "deposits/DepositAnalysis.h"
#include "sim/FieldAverager.h"
#include "sim/OutputHook.h"

namespace clogsim::render {

class OffscreenContext;
class FlowView;
class MicroscopeView;

class FrameWriter : public OutputHook {
 public:
  /// `config.output.frame_interval` must be > 0. Frames are width x height pixels.
  explicit FrameWriter(const Config& config, int width = 1280, int height = 720);
  ~FrameWriter() override;
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  void save(NamedArrays& out) const override;
  void restore(const NamedArrays& in) override;
  std::uint64_t bytesWritten() const override { return bytes_; }
  std::string name() const override { return folderName(); }

  /// "frames_microscope" or "frames_flow".
  std::string folderName() const;
  /// The discs of `s` as the views draw them (state from `analysis`).
  static DiscSet discsOf(const State& s, const DepositAnalysis& analysis);

 private:
  void writeFrame(const State& s);

  std::int64_t interval_;
  std::int64_t sampleInterval_;
  FrameView view_;
  int width_, height_;
  double lx_, ly_, secondsPerTime_, topSpeed_;
  DepositAnalysis analysis_;
  std::unique_ptr<FieldAverager> averager_;  ///< flow view only
  std::string folder_;
  std::uint64_t bytes_ = 0;
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<FlowView> flow_;
  std::unique_ptr<MicroscopeView> microscope_;
};

}  // namespace clogsim::render
