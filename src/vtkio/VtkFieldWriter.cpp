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
  vtkseries::addCellArray(img, "velocity", {&f.vx, &f.vy, nullptr});
  vtkseries::addCellArray(img, "speed", {&f.speed});
  vtkseries::addCellArray(img, "density", {&f.density});
  vtkseries::addCellArray(img, "temperature", {&f.temperature});
  vtkseries::addCellArray(img, "vorticity", {&f.vorticity});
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
