#pragma once
// `clogsim bench render`: frames per second of every view at a given size,
// on synthetic data shaped like the default job (a 450 x 75-cell capillary
// with 191 discs, a 76-point profile, a 120-row time series, a 100-row
// coverage history of 90 segments).
#include <string>

namespace clogsim::render {

struct RenderBenchOptions {
  int frames = 20;  ///< timed frames per view, after one untimed (shader compilation)
  int width = 1280;
  int height = 720;
  std::string saveDir;  ///< if set, the last frame of each view is written there as PNG, to look at
};

/// Prints one line per view to stdout; returns the process exit code.
int benchRender(const RenderBenchOptions& options);

}  // namespace clogsim::render
