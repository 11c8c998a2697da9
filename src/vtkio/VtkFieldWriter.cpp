#include "vtkio/VtkFieldWriter.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include "core/Files.h"

namespace clogsim {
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

}  // namespace

VtkFieldWriter::VtkFieldWriter(const Config& config)
    : interval_(config.output.vtkInterval),
      sampleInterval_(config.output.fieldSampleInterval),
      secondsPerTime_(config.output.secondsPerTime),
      averager_(config) {}

void VtkFieldWriter::begin(const State& s, const std::string& dir, bool restarted) {
  series_.begin(s, dir, restarted);
}

void VtkFieldWriter::afterStep(const State& s) {
  const auto step = static_cast<std::int64_t>(s.step);
  if (step % sampleInterval_ == 0) averager_.sample(s);
  if (step % interval_ != 0) return;
  writeFile(s, series_.pathFor(s));
  averager_.reset();
  series_.added(s);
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
  vtkseries::addTimeFieldData(fd, s, secondsPerTime_);
  vtkNew<vtkIntArray> samples;
  samples->SetName("Samples");
  samples->InsertNextValue(static_cast<int>(f.samples));
  fd->AddArray(samples);
  vtkseries::addProvenanceFieldData(
      fd, s,
      "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; velocity, speed "
      "a0/t0; density particles/a0^2; temperature kT; vorticity 1/t0; cell data averaged over Samples "
      "samples since the previous file");
  vtkNew<vtkXMLImageDataWriter> w;
  vtkseries::writeAtomic(w, img, path);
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
