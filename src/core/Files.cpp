#include "core/Files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "clogsim_revision.h"

namespace clogsim {
namespace fs = std::filesystem;

void writeFileAtomic(const std::string& path, const std::string& text, bool sync) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw IoError("cannot write '" + tmp + "': " + std::strerror(errno));
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                    (!sync || ::fsync(::fileno(f)) == 0);
    const int err = errno;
    if (std::fclose(f) != 0 || !ok) {
      std::remove(tmp.c_str());
      throw IoError("cannot write '" + path + "': " + std::strerror(ok ? errno : err));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot replace '" + path + "': " + std::strerror(err));
  }
}

void prepareOutputDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create output directory '" + dir + "': " + ec.message());
  if (!fs::is_directory(dir)) throw IoError("output path '" + dir + "' is not a directory");
  // Probe with a real file: access() says yes to root even on a read-only mount.
  const std::string probe = (fs::path(dir) / (".clogsim-probe." + std::to_string(::getpid()))).string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw IoError("output directory '" + dir + "' is not writable: " + std::strerror(errno));
  std::fclose(f);
  std::remove(probe.c_str());
}

std::string versionString() { return std::string("clogsim ") + CLOGSIM_VERSION + ", revision " + CLOGSIM_REVISION; }

std::string provenanceComment(const std::string& prefix) {
  return prefix + "program: " + versionString() + "\n";
}

}  // namespace clogsim
