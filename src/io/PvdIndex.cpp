#include "io/PvdIndex.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/Files.h"

namespace clogsim {

std::string PvdIndex::fileName(const std::string& stem, std::uint64_t step, const std::string& ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "_%012llu.", static_cast<unsigned long long>(step));
  return stem + buf + ext;
}

void PvdIndex::loadUpTo(std::uint64_t step) {
  entries_.clear();
  if (!std::filesystem::exists(path_)) return;  // stopped before the first file of the series
  std::ifstream f(path_);
  if (!f) throw IoError("restart: cannot read the series index '" + path_ + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  static const std::regex entry(
      R"re(<DataSet\s+timestep="([^"]+)"[^>]*\sfile="([^"]*_([0-9]+)\.[A-Za-z]+)")re");
  entries_.clear();
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    const std::uint64_t s = std::stoull((*it)[3].str());
    if (s <= step) entries_.push_back({s, std::stod((*it)[1].str()), (*it)[2].str()});
  }
}

void PvdIndex::add(std::uint64_t step, double time, const std::string& relativeFile) {
  entries_.push_back({step, time, relativeFile});
  write();
}

void PvdIndex::write() const {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- " << versionString() << "; timestep: simulation time in t0 -->\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  char t[32];
  for (const Entry& e : entries_) {
    std::snprintf(t, sizeof t, "%.17g", e.time);
    os << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  }
  os << "  </Collection>\n</VTKFile>\n";
  writeFileAtomic(path_, os.str(), /*sync=*/false);
}

}  // namespace clogsim
