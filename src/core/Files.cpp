#include "core/Files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "clogsim_revision.h"

namespace clogsim {
namespace fs = std::filesystem;

void fsyncDirectory(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  const int fd = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string writeError(const std::string& path, int err) {
  std::string what = "cannot write '" + path + "': " + std::strerror(err);
  if (err != ENOSPC && err != EDQUOT) return what;
  std::error_code ec;
  fs::path dir = fs::path(path).parent_path();
  const fs::space_info space = fs::space(dir.empty() ? fs::path(".") : dir, ec);
  if (ec) return what + " (the disk is full)";
  char buf[160];
  std::snprintf(buf, sizeof buf, " (the disk is full: %.1f MB free of %.1f MB; free some space and continue with --restart)",
                static_cast<double>(space.available) / 1e6, static_cast<double>(space.capacity) / 1e6);
  return what + buf;
}

void writeFileAtomic(const std::string& path, const std::string& text, bool sync) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw IoError(writeError(tmp, errno));
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                    (!sync || ::fsync(::fileno(f)) == 0);
    const int err = errno;
    const bool closed = std::fclose(f) == 0;
    const int closeErr = errno;
    if (!closed || !ok) {
      std::remove(tmp.c_str());
      throw IoError(writeError(path, ok ? closeErr : err));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot replace '" + path + "': " + std::strerror(err));
  }
  if (sync) fsyncDirectory(path);
}

int removeStaleTemporaries(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const std::size_t at = n.rfind(".tmp.");
    if (at == std::string::npos || at + 5 >= n.size() || !e.is_regular_file(ec)) continue;
    if (n.find_first_not_of("0123456789", at + 5) != std::string::npos) continue;
    if (fs::remove(e.path(), ec)) ++removed;
  }
  return removed;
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
