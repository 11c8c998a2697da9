#include "io/PvdIndex.h"

#include <algorithm>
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

int PvdIndex::rebuildUpTo(std::uint64_t step, double dt, const std::string& stem, const std::string& ext) {
  std::vector<Entry> listed;
  try {
    loadUpTo(step);
    listed = entries_;
  } catch (const IoError&) {
  }
  entries_.clear();
  namespace fs = std::filesystem;
  const fs::path folder = fs::path(path_).parent_path() / stem;
  const std::regex name(stem + "_([0-9]{12})(_p[0-9]+)?\\.(p?)" + ext);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (!e.is_regular_file() || !std::regex_match(file, m, name)) continue;
    const std::uint64_t s = std::stoull(m[1].str());
    if (s > step) {
      fs::remove(e.path(), ec);  // the abandoned future of the run
      continue;
    }
    if (m[2].matched) continue;  // a piece: its .p<ext> is the entry
    entries_.push_back({s, static_cast<double>(s) * dt, stem + "/" + file});
  }
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) { return a.step < b.step; });
  int differ = static_cast<int>(entries_.size() > listed.size() ? entries_.size() - listed.size()
                                                                : listed.size() - entries_.size());
  for (std::size_t i = 0; i < std::min(entries_.size(), listed.size()); ++i)
    if (entries_[i].step != listed[i].step || entries_[i].file != listed[i].file) ++differ;
  if (differ > 0) write();
  return differ;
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
