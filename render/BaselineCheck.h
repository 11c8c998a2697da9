#pragma once
// Image regression tests against PNG baselines kept in the source tree.
//
//   BaselineCheck check(CLOGSIM_SOURCE_DIR "/tests/baselines", CLOGSIM_BINARY_DIR "/image-failures");
//   BaselineResult r = check.compare(image, "flow_view");  // tests/baselines/flow_view.png
//   CHECK(r.passed);  INFO(r.message);
//
// The verdict is compareImages(image, baseline).within(maxError) (see
// ImageCompare.h for what the error counts; the default 10 means "about ten
// pixels entirely wrong", with a per-channel tolerance of 16 levels).
// A failure writes the rendered image and a difference image into the
// failure folder, as <name>.png and <name>.diff.png, and says so in the message.
//
// Baselines change only on request: with CLOGSIM_UPDATE_BASELINES=1 in the
// environment (or update = true) compare() writes the image as the new
// baseline and passes. A missing baseline fails with the command to create it.
#include <string>

class vtkImageData;

namespace clogsim::render {

struct BaselineResult {
  bool passed = false;
  bool updated = false;   ///< the baseline was (re)written on request
  double error = 0.0;     ///< compareImages' error; +inf for a size mismatch or a missing baseline
  std::string message;    ///< what happened, with the files written
};

class BaselineCheck {
 public:
  BaselineCheck(std::string baselineDir, std::string failureDir, double maxError = 10.0);

  /// The baseline file of `name`.
  std::string baselinePath(const std::string& name) const;
  BaselineResult compare(vtkImageData* image, const std::string& name) const;

  /// Whether compare() rewrites baselines: set from CLOGSIM_UPDATE_BASELINES=1.
  bool update = false;
  int channelTolerance;
  double maxError;

 private:
  std::string baselineDir_;
  std::string failureDir_;
};

}  // namespace clogsim::render
