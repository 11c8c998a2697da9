#include "core/SystemMemory.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace clogsim {

std::uint64_t parseMemAvailable(const std::string& meminfo) {
  std::istringstream in(meminfo);
  std::string name, unit;
  std::uint64_t value = 0;
  while (in >> name >> value) {
    std::getline(in, unit);
    if (name == "MemAvailable:") return value * (unit.find("kB") != std::string::npos ? 1024u : 1u);
  }
  return 0;
}

std::uint64_t availableMemoryBytes() {
  std::ifstream f("/proc/meminfo");
  if (!f) return 0;
  std::stringstream s;
  s << f.rdbuf();
  return parseMemAvailable(s.str());
}

std::string formatBytes(double bytes) {
  char buf[32];
  const double gb = bytes / 1e9;
  if (gb >= 10.0) std::snprintf(buf, sizeof buf, "%.0f GB", gb);
  else if (gb >= 1.0) std::snprintf(buf, sizeof buf, "%.1f GB", gb);
  else std::snprintf(buf, sizeof buf, "%.0f MB", bytes / 1e6);
  return buf;
}

}  // namespace clogsim
