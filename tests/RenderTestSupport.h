#pragma once
// Shared by the image regression tests: where baselines live and where a
// failing test leaves its pictures.
//
// Baselines: tests/baselines/<name>.png in the source tree, 640 x 360.
// A failing comparison writes <build>/image-failures/<name>.png (what was
// rendered) and <name>.diff.png (where it differs).
// Refresh baselines only on purpose, then look at them before committing:
//   CLOGSIM_UPDATE_BASELINES=1 ctest --test-dir build -R baseline
// (every image test has "baseline" in its name).
#include <cstdlib>

#include "BaselineCheck.h"

namespace clogsim::test {

inline constexpr int kBaselineWidth = 640;
inline constexpr int kBaselineHeight = 360;

inline render::BaselineCheck baselines() {
  return render::BaselineCheck(CLOGSIM_SOURCE_DIR "/tests/baselines", CLOGSIM_BINARY_DIR "/image-failures");
}

}  // namespace clogsim::test
