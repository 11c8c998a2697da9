#include "vtkio/VtkFieldWriter.h"

#include <unistd.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLImageDataWriter.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "io/OutputFiles.h"

namespace clogsim {
namespace fs = std::filesystem;
namespace {

void addCellArray(vtkImageData* img, const char* name, const std::vector<const std::vector<double>*>& comps) {
  vtkNew<vtkFloatArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3 == comps.size() ? 3 : static_cast<int>(comps.size()));
  const std::size_t n = comps[0]->size();
  a->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* out = a->GetPointer(0);
  const std::size_t nc = comps.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nc; ++k)
      out[i * nc + k] = comps[k] ? static_cast<float>((*comps[k])[i]) : 0.0f;
  img->GetCellData()->AddArray(a);
}

void addFieldString(vtkFieldData* fd, const char* name, const std::string& value) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void addFieldDouble(vtkFieldData* fd, const char* name, double value) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

}  // namespace

VtkFieldWriter::VtkFieldWriter(const Config& config)
    : interval_(config.output.vtkInterval),
      sampleInterval_(config.output.fieldSampleInterval),
      secondsPerTime_(config.output.secondsPerTime),
      averager_(config) {}

void VtkFieldWriter::begin(const State& s, const std::string& dir, bool restarted) {
  dir_ = dir;
  index_ = std::make_unique<PvdIndex>((fs::path(dir) / "fields.pvd").string());
  if (restarted) index_->loadUpTo(s.step);  // reads only: nothing is written before the first new file
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "fields", ec);
  if (ec) throw IoError("cannot create '" + (fs::path(dir) / "fields").string() + "': " + ec.message());
}

void VtkFieldWriter::afterStep(const State& s) {
  const auto step = static_cast<std::int64_t>(s.step);
  if (step % sampleInterval_ == 0) averager_.sample(s);
  if (step % interval_ != 0) return;
  const std::string rel = "fields/" + PvdIndex::fileName("fields", s.step, "vti");
  const std::string path = (fs::path(dir_) / rel).string();
  writeFile(s, path);
  bytes_ += fs::file_size(path);
  averager_.reset();
  index_->add(s.step, s.time(), rel);
}

void VtkFieldWriter::writeFile(const State& s, const std::string& path) const {
  const CellFields f = averager_.average();
  vtkNew<vtkImageData> img;
  img->SetDimensions(f.nx + 1, f.ny + 1, 1);  // points: cells are nx x ny
  img->SetOrigin(0.0, 0.0, 0.0);
  img->SetSpacing(1.0, 1.0, 1.0);
  addCellArray(img, "velocity", {&f.vx, &f.vy, nullptr});
  addCellArray(img, "speed", {&f.speed});
  addCellArray(img, "density", {&f.density});
  addCellArray(img, "temperature", {&f.temperature});
  addCellArray(img, "vorticity", {&f.vorticity});
  img->GetCellData()->SetActiveVectors("velocity");
  img->GetCellData()->SetActiveScalars("speed");

  vtkFieldData* fd = img->GetFieldData();
  addFieldDouble(fd, "TimeValue", s.time());
  vtkNew<vtkTypeInt64Array> step;
  step->SetName("Step");
  step->InsertNextValue(static_cast<vtkTypeInt64>(s.step));
  fd->AddArray(step);
  addFieldDouble(fd, "PhysicalTime",
                 secondsPerTime_ > 0 ? s.time() * secondsPerTime_ : std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkIntArray> samples;
  samples->SetName("Samples");
  samples->InsertNextValue(static_cast<int>(f.samples));
  fd->AddArray(samples);
  addFieldString(fd, "Program", versionString());
  addFieldString(fd, "Config", s.config.toToml());
  addFieldString(
      fd, "Units",
      "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; velocity, speed "
      "a0/t0; density particles/a0^2; temperature kT; vorticity 1/t0; cell data averaged over Samples "
      "samples since the previous file");

  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(img);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();  // raw binary, not base64
  w->SetCompressorTypeToZLib();
  w->SetCompressionLevel(1);  // averaged noise hardly compresses better at 9, and level 1 is several times faster
  w->SetHeaderTypeToUInt64();
  if (w->Write() != 1 || w->GetErrorCode() != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw IoError("cannot rename '" + tmp + "': " + std::strerror(err));
  }
}

void VtkFieldWriter::save(NamedArrays& out) const { averager_.save(out, "fields."); }

void VtkFieldWriter::restore(const NamedArrays& in) {
  try {
    averager_.restore(in, "fields.");
  } catch (const std::runtime_error& e) {
    throw IoError(std::string("restart: ") + e.what());
  }
}

}  // namespace clogsim
