#include "BaselineCheck.h"

#include <vtkImageData.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "ImageCompare.h"
#include "ImageIO.h"

namespace clogsim::render {
namespace fs = std::filesystem;

BaselineCheck::BaselineCheck(std::string baselineDir, std::string failureDir, double maxErrorAllowed)
    : channelTolerance(kDefaultChannelTolerance),
      maxError(maxErrorAllowed),
      baselineDir_(std::move(baselineDir)),
      failureDir_(std::move(failureDir)) {
  const char* env = std::getenv("CLOGSIM_UPDATE_BASELINES");
  update = env && std::strcmp(env, "1") == 0;
}

std::string BaselineCheck::baselinePath(const std::string& name) const {
  return (fs::path(baselineDir_) / (name + ".png")).string();
}

BaselineResult BaselineCheck::compare(vtkImageData* image, const std::string& name) const {
  BaselineResult r;
  const std::string baseline = baselinePath(name);
  if (update) {
    fs::create_directories(baselineDir_);
    writePng(image, baseline);
    r.passed = r.updated = true;
    r.message = "baseline rewritten on request (CLOGSIM_UPDATE_BASELINES=1): " + baseline;
    return r;
  }
  std::ostringstream msg;
  if (!fs::exists(baseline)) {
    r.error = std::numeric_limits<double>::infinity();
    msg << "no baseline " << baseline << "; create it with CLOGSIM_UPDATE_BASELINES=1 ctest -R '" << name
        << "' (then look at the PNG before committing it)";
  } else {
    const vtkSmartPointer<vtkImageData> expected = readPng(baseline);
    const ImageComparison c = compareImages(image, expected, channelTolerance);
    r.error = c.error;
    r.passed = c.within(maxError);
    if (r.passed) {
      msg << name << ": error " << c.error << " <= " << maxError;
      r.message = msg.str();
      return r;
    }
    msg << name << ": " << (c.sameSize ? "" : "size differs from the baseline; ") << "error " << c.error
        << " > " << maxError << " against " << baseline;
    fs::create_directories(failureDir_);
    if (auto diff = differenceImage(image, expected, channelTolerance)) {
      const std::string diffPath = (fs::path(failureDir_) / (name + ".diff.png")).string();
      writePng(diff, diffPath);
      msg << "; difference image " << diffPath;
    }
  }
  fs::create_directories(failureDir_);
  const std::string testPath = (fs::path(failureDir_) / (name + ".png")).string();
  writePng(image, testPath);
  msg << "; rendered image " << testPath;
  r.message = msg.str();
  return r;
}

}  // namespace clogsim::render
