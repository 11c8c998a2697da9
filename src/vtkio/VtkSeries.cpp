#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "vtkio/VtkSeries.h"

#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLWriter.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/Files.h"
#include "vtkio/VtkMessages.h"

namespace clogsim {
namespace fs = std::filesystem;

namespace vtkseries {

void addFieldString(vtkFieldData* fd, const char* name, const std::string& value) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void addCellArray(vtkImageData* img, const char* name, const std::vector<const std::vector<double>*>& comps) {
  vtkNew<vtkFloatArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(static_cast<int>(comps.size()));
  const std::size_t n = comps[0]->size();
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* out = a->GetPointer(0);
  const std::size_t nc = comps.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nc; ++k)
      out[i * nc + k] = comps[k] ? static_cast<float>((*comps[k])[i]) : 0.0f;
  img->GetCellData()->AddArray(a);
}


void addFieldDouble(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void addTimeFieldData(vtkFieldData* fd, const State& s, double secondsPerTime) {
  addFieldDouble(fd, "TimeValue", s.time());
  vtkNew<vtkTypeInt64Array> step;
  step->SetName("Step");
  step->InsertNextValue(static_cast<vtkTypeInt64>(s.step));
  fd->AddArray(step);
  addFieldDouble(fd, "PhysicalTime",
                 secondsPerTime > 0 ? s.time() * secondsPerTime : std::numeric_limits<double>::quiet_NaN());
}

void addProvenanceFieldData(vtkFieldData* fd, const State& s, const std::string& units) {
  addFieldString(fd, "Program", versionString());
  addFieldString(fd, "Config", toToml(s.config));
  addFieldString(fd, "Units", units);
}

void writeAtomic(vtkXMLWriter* w, vtkDataObject* data, const std::string& path) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  w->SetFileName(tmp.c_str());
  w->SetInputData(data);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary, not base64
  w->SetCompressorTypeToZLib();
  w->SetCompressionLevel(1);  // several times faster than 9, and noisy data hardly compresses better
  w->SetHeaderTypeToUInt64();
  const vtkmessages::ErrorWatch vtkSays;
  if (w->Write() != 1 || w->GetErrorCode() != 0) {
    const unsigned long code = w->GetErrorCode();
    std::remove(tmp.c_str());
    // The writers' error code is errno (ENOSPC for a full disk) or one of vtkErrorCode's.
    if (code == ENOSPC || code == EDQUOT || code == vtkErrorCode::OutOfDiskSpaceError)
      throw IoError(writeError(path, ENOSPC));
    std::string why = vtkSays.first();
    if (code > 0 && code < vtkErrorCode::FirstVTKErrorCode) why = std::strerror(static_cast<int>(code));
    else if (code == vtkErrorCode::CannotOpenFileError) why = "cannot create the file";
    throw IoError("cannot write '" + path + "'" + (why.empty() ? "" : ": " + why));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot rename '" + tmp + "': " + std::strerror(err));
  }
}

std::string pieceName(const std::string& stem, std::uint64_t step, int rank) {
  std::string name = PvdIndex::fileName(stem, step, "vti");
  return name.insert(name.size() - 4, "_p" + std::to_string(rank));
}

std::string pvtiText(const Extent& whole, const std::vector<std::pair<std::string, int>>& cellArrays,
                     const std::vector<Extent>& pieces, const std::string& stem, std::uint64_t step) {
  auto extent = [](const Extent& e) {
    std::string t;
    for (const int v : e) t += (t.empty() ? "" : " ") + std::to_string(v);
    return t;
  };
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"PImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <PImageData WholeExtent=\"" << extent(whole)
     << "\" GhostLevel=\"0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
     << "    <PCellData Scalars=\"" << cellArrays.at(1).first << "\" Vectors=\"" << cellArrays.at(0).first << "\">\n";
  for (const auto& [name, comps] : cellArrays)
    os << "      <PDataArray type=\"Float32\" Name=\"" << name << "\" NumberOfComponents=\"" << comps << "\"/>\n";
  os << "    </PCellData>\n";
  for (std::size_t r = 0; r < pieces.size(); ++r)
    os << "    <Piece Extent=\"" << extent(pieces[r]) << "\" Source=\"" << pieceName(stem, step, static_cast<int>(r))
       << "\"/>\n";
  os << "  </PImageData>\n</VTKFile>\n";
  return os.str();
}

}  // namespace vtkseries

void VtkSeries::begin(const State& s, const std::string& dir, bool restarted) {
  dir_ = dir;
  index_ = std::make_unique<PvdIndex>((fs::path(dir) / (stem_ + ".pvd")).string());
  // The serial extension: the index takes the parallel form (.pvti) of the files too.
  const std::string serial = ext_.rfind('p', 0) == 0 ? ext_.substr(1) : ext_;
  if (restarted && index_->rebuildUpTo(s.step, s.config.solvent.dt, stem_, serial) > 0)
    std::fprintf(stderr, "clogsim: warning: '%s' did not list the %s files on disk; rebuilt from them\n",
                 index_->path().c_str(), stem_.c_str());
  std::error_code ec;
  fs::create_directories(fs::path(dir) / stem_, ec);
  if (ec) throw IoError("cannot create '" + (fs::path(dir) / stem_).string() + "': " + ec.message());
}

std::string VtkSeries::relative(const State& s) const {
  return stem_ + "/" + PvdIndex::fileName(stem_, s.step, ext_);
}

std::string VtkSeries::pathFor(const State& s) const { return (fs::path(dir_) / relative(s)).string(); }

void VtkSeries::added(const State& s, std::uint64_t alsoBytes) {
  bytes_ += fs::file_size(pathFor(s)) + alsoBytes;
  index_->add(s.step, s.time(), relative(s));
}

}  // namespace clogsim
