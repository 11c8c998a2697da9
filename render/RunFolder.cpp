#include "RunFolder.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>
#include <vtkXMLReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/Files.h"
#include "io/PvdIndex.h"
#include "vtkio/VtkMessages.h"

namespace clogsim::render {
namespace fs = std::filesystem;
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

double number(const std::string& text, const std::string& what, const std::string& file) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (trim(text.substr(used)).empty()) return v;
  } catch (const std::exception&) {
  }
  throw IoError("'" + file + "': " + what + " '" + text + "' is not a number");
}

// VTK's XML readers report a damaged file through vtkErrorMacro (on the
// reader or on its parser) and carry on with an empty or partial output.
// While one is reading, this output window takes VTK's messages instead of
// stderr, so the caller can throw the first error as one line.
class CapturingOutputWindow : public vtkOutputWindow {
 public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow)
  void DisplayErrorText(const char* text) override {
    if (errors.empty() && text) errors = text;
    failed = true;
  }
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
  void DisplayText(const char*) override {}
  bool failed = false;
  std::string errors;
};
vtkStandardNewMacro(CapturingOutputWindow);

class ReaderErrors {
 public:
  ReaderErrors() : previous_(vtkOutputWindow::GetInstance()), display_(vtkObject::GetGlobalWarningDisplay()) {
    previous_->Register(nullptr);  // keep it alive while ours is installed
    vtkOutputWindow::SetInstance(window_);
    vtkObject::GlobalWarningDisplayOn();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);  // VTK also logs errors to stderr itself
  }
  ~ReaderErrors() {
    vtkLogger::SetStderrVerbosity(static_cast<vtkLogger::Verbosity>(vtkmessages::stderrVerbosity()));
    vtkObject::SetGlobalWarningDisplay(display_);
    vtkOutputWindow::SetInstance(previous_);
    previous_->UnRegister(nullptr);
  }
  ReaderErrors(const ReaderErrors&) = delete;
  ReaderErrors& operator=(const ReaderErrors&) = delete;
  // Throws IoError if VTK reported an error while this was installed.
  void check(const std::string& path) const {
    if (!window_->failed) return;
    std::string why = window_->errors;
    const auto colon = why.rfind(": ");  // VTK's text begins with the file, line and class
    if (colon != std::string::npos) why = why.substr(colon + 2);
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    while (!why.empty() && (why.back() == ' ' || why.back() == '.')) why.pop_back();
    throw IoError("'" + path + "' is damaged or not a VTK XML file" + (why.empty() ? "" : " (" + why + ")"));
  }

 private:
  vtkOutputWindow* previous_;
  int display_;
  vtkNew<CapturingOutputWindow> window_;
};

}  // namespace

RunInfo readRunInfo(const std::string& runDir) {
  const std::string path = (fs::path(runDir) / "config.toml").string();
  std::ifstream in(path);
  if (!in) throw IoError("'" + path + "': no such file (is '" + runDir + "' a clogsim run folder?)");
  std::map<std::string, std::string> keys;
  std::string line, section;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    line = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = trim(line.substr(1, line.find(']') - 1));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    keys[section + "." + trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  RunInfo r;
  auto get = [&](const char* key, double& v, bool required) {
    const auto it = keys.find(key);
    if (it == keys.end()) {
      if (required) throw IoError("'" + path + "' has no " + key);
      return;
    }
    v = number(it->second, key, path);
  };
  get("box.lx", r.lx, true);
  get("box.ly", r.ly, true);
  get("box.lz", r.lz, false);
  get("colloids.diameter", r.diameter, false);
  get("colloids.eps_cc", r.epsCC, false);
  get("solvent.dt", r.dt, false);
  get("output.seconds_per_time", r.secondsPerTime, false);
  auto walls = [&](const char* key) {  // "walls" (the default) or "periodic"
    const auto it = keys.find(key);
    return it == keys.end() || it->second.find("periodic") == std::string::npos;
  };
  r.wallsX = walls("box.x_boundary");
  r.wallsZ = walls("box.z_boundary");
  if (!(r.lx > 0.0) || !(r.ly > 0.0)) throw IoError("'" + path + "': box.lx and box.ly must be > 0");
  return r;
}

std::vector<SeriesEntry> readSeries(const std::string& runDir, const std::string& name,
                                    const std::string& need) {
  const fs::path index = fs::path(runDir) / (name + ".pvd");
  if (!fs::exists(index)) throw IoError("'" + runDir + "' has no " + name + ".pvd (" + need + ")");
  PvdIndex pvd(index.string());
  pvd.loadUpTo(UINT64_MAX);
  if (pvd.entries().empty()) throw IoError("'" + index.string() + "' lists no files (" + need + ")");
  std::vector<SeriesEntry> out;
  for (const auto& e : pvd.entries()) out.push_back({e.step, e.time, (fs::path(runDir) / e.file).string()});
  std::sort(out.begin(), out.end(),
            [](const SeriesEntry& a, const SeriesEntry& b) { return a.step < b.step; });
  return out;
}

const SeriesEntry& entryAt(const std::vector<SeriesEntry>& series, std::uint64_t step,
                           const std::string& name) {
  for (const SeriesEntry& e : series)
    if (e.step == step) return e;
  std::ostringstream os;
  os << "step " << step << " was not saved in " << name << ".pvd (saved: ";
  const std::size_t n = series.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (n > 8 && i == 3) {
      os << "..., ";
      i = n - 3;
    }
    os << series[i].step << (i + 1 < n ? ", " : "");
  }
  os << ")";
  throw IoError(os.str());
}

const SeriesEntry* entryAtOrBefore(const std::vector<SeriesEntry>& series, std::uint64_t step) {
  const SeriesEntry* found = nullptr;
  for (const SeriesEntry& e : series)
    if (e.step <= step) found = &e;
  return found;
}

SpeedVolume readSpeedVolume(const std::string& path) {
  if (!fs::exists(path)) throw IoError("'" + path + "': no such file");
  // An MPI run's fields are a .pvti naming one piece per rank.
  const bool pieces = fs::path(path).extension() == ".pvti";
  vtkSmartPointer<vtkXMLReader> reader;
  if (pieces) reader = vtkSmartPointer<vtkXMLPImageDataReader>::New();
  else reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
  ReaderErrors errors;
  reader->SetFileName(path.c_str());
  reader->Update();
  errors.check(path);
  vtkImageData* img = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  if (reader->GetErrorCode() != 0 || !img) throw IoError("'" + path + "': not a readable VTK image file");
  vtkDataArray* speed = img->GetCellData()->GetArray("speed");
  if (!speed) throw IoError("'" + path + "' has no cell array 'speed'");
  int dims[3];
  img->GetDimensions(dims);
  SpeedVolume v;
  v.nx = dims[0] - 1, v.ny = dims[1] - 1, v.nz = std::max(1, dims[2] - 1);
  if (v.nx < 1 || v.ny < 1 || speed->GetNumberOfTuples() != static_cast<vtkIdType>(v.nx) * v.ny * v.nz)
    throw IoError("'" + path + "': 'speed' does not match the image's cells");
  v.cellSize = img->GetSpacing()[0];
  v.values.resize(static_cast<std::size_t>(speed->GetNumberOfTuples()));
  for (vtkIdType c = 0; c < speed->GetNumberOfTuples(); ++c)
    v.values[static_cast<std::size_t>(c)] = speed->GetComponent(c, 0);
  return v;
}

FlowField readSpeedField(const std::string& path, int sliceZ) { return readSpeedVolume(path).layer(sliceZ); }

SphereSet readSpheres(const std::string& path, double defaultRadius) {
  if (!fs::exists(path)) throw IoError("'" + path + "': no such file");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  ReaderErrors errors;
  reader->SetFileName(path.c_str());
  reader->Update();
  errors.check(path);
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !grid)
    throw IoError("'" + path + "': not a readable VTK unstructured grid");
  vtkDataArray* radius = grid->GetPointData()->GetArray("radius");
  vtkDataArray* state = grid->GetPointData()->GetArray("state");
  SphereSet d;
  const vtkIdType n = grid->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    const double r = radius ? radius->GetComponent(i, 0) : defaultRadius;
    const int s = state ? static_cast<int>(std::lround(state->GetComponent(i, 0))) : 0;
    d.add(p[0], p[1], p[2], r > 0.0 ? r : defaultRadius, static_cast<DiscState>(s));
  }
  return d;
}

DiscSet readDiscs(const std::string& path, double defaultRadius) {
  return readSpheres(path, defaultRadius).discs;
}

CoverageHistory readCoverage(const std::string& runDir, const RunInfo& info) {
  const std::string path = (fs::path(runDir) / "coverage.csv").string();
  std::ifstream in(path);
  if (!in)
    throw IoError("'" + runDir +
                  "' has no coverage.csv (the deposit map needs a run with colloids and walls)");
  CoverageHistory h;
  h.length = info.ly;
  const bool hours = info.secondsPerTime > 0.0;
  h.timeUnit = hours ? "h" : "t0";
  std::map<std::uint64_t, std::vector<double>> rows[4];  // walls 0, 1 (x); 2, 3 (z, a 3-D slot)
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    if (!header) {  // "step,wall,coverage..."
      header = true;
      if (line.rfind("step", 0) == 0) continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(trim(c));
    const std::string where = "line " + std::to_string(lineNo);
    if (cells.size() < 3) throw IoError("'" + path + "' " + where + ": expected step,wall,coverage...");
    const auto step = static_cast<std::uint64_t>(number(cells[0], where + " step", path));
    const int wall = static_cast<int>(number(cells[1], where + " wall", path));
    if (wall < 0 || wall > 3) throw IoError("'" + path + "' " + where + ": wall must be 0 to 3");
    std::vector<double> v;
    for (std::size_t k = 2; k < cells.size(); ++k) v.push_back(number(cells[k], where + " coverage", path));
    rows[wall][step] = v;
  }
  std::vector<int> walls;  // the walls that have rows
  for (int w = 0; w < 4; ++w)
    if (!rows[w].empty()) walls.push_back(w);
  if (walls.empty()) throw IoError("'" + path + "' has no coverage rows yet");
  if (rows[0].empty() || rows[1].empty())
    throw IoError("'" + path + "' has no rows for both walls in x (the deposit map needs box.x_boundary = walls)");
  for (const auto& [step, v0] : rows[walls.front()]) {
    bool complete = true;  // a half-written last group of rows is left out
    for (const int w : walls) {
      const auto it = rows[w].find(step);
      if (it == rows[w].end()) {
        complete = false;
        break;
      }
      if (it->second.size() != v0.size() || (h.times.size() > 0 && v0.size() != h.wall[walls.front()].front().size()))
        throw IoError("'" + path + "': rows of step " + std::to_string(step) + " have a different segment count");
    }
    if (!complete) continue;
    const double t = static_cast<double>(step) * info.dt;
    h.times.push_back(hours ? t * info.secondsPerTime / 3600.0 : t);
    for (const int w : walls) h.wall[w].push_back(rows[w].at(step));
  }
  if (h.times.empty()) throw IoError("'" + path + "' has no step with rows for both walls");
  return h;
}

std::string timeLabel(double time, double secondsPerTime) {
  char buf[64];
  if (secondsPerTime > 0.0) {
    const double hours = time * secondsPerTime / 3600.0;
    std::snprintf(buf, sizeof buf, "t = %.3g h", hours);
  } else {
    std::snprintf(buf, sizeof buf, "t = %.4g t0", time);
  }
  return buf;
}

}  // namespace clogsim::render
