// The build without ParaView Catalyst: the program is the same, and asking
// for Catalyst says why it is not there instead of failing later.
#include "catalyst/CatalystRun.h"
#include "core/Errors.h"

namespace clogsim::catalyst {
namespace {

[[noreturn]] void unavailable() {
  throw ConfigError(
      "--catalyst: this clogsim was built without ParaView Catalyst (CMake found no ParaView 5.11 "
      "Catalyst libraries, or CLOGSIM_CATALYST=OFF); install paraview-dev and python3-paraview, then "
      "re-configure with cmake -DCLOGSIM_CATALYST=ON");
}

}  // namespace

bool available() { return false; }

void checkScripts(const std::vector<std::string>& scripts) {
  if (!scripts.empty()) unavailable();
}

std::unique_ptr<OutputHook> makeHook(const Config&, const std::vector<std::string>&) { unavailable(); }

}  // namespace clogsim::catalyst
