#include "io/RunRecord.h"

#include <filesystem>

#include "core/Files.h"
#include "io/ConfigFile.h"

namespace clogsim {

void RunRecord::begin(const State& s, const std::string& dir, bool) {
  writeFileAtomic((std::filesystem::path(dir) / "config.toml").string(), provenanceComment() + "\n" + toToml(s.config));
}

}  // namespace clogsim
