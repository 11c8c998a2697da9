#include "vtkio/VtkDepositWriter.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

namespace clogsim {

VtkDepositWriter::VtkDepositWriter(const Config& config)
    : interval_(config.output.vtkInterval),
      secondsPerTime_(config.output.secondsPerTime),
      analysis_(Channel(config.box), config.colloids),
      map_(Channel(config.box)) {}

void VtkDepositWriter::begin(const State& s, const std::string& dir, bool restarted) {
  series_.begin(s, dir, restarted);
}

void VtkDepositWriter::afterStep(const State& s) {
  if (static_cast<std::int64_t>(s.step) % interval_ != 0) return;
  writeFile(s, series_.pathFor(s));
  series_.added(s);
}

void VtkDepositWriter::writeFile(const State& s, const std::string& path) const {
  const DepositMapFields f = map_.compute(s.colloids, analysis_.analyse(s.colloids));
  vtkNew<vtkImageData> img;
  img->SetDimensions(f.nx + 1, f.ny + 1, 1);  // points: cells are nx x ny
  img->SetOrigin(0.0, 0.0, 0.0);
  img->SetSpacing(1.0, 1.0, 1.0);
  auto add = [&](const char* name, const std::vector<double>& v) {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), static_cast<float>(v[i]));
    img->GetCellData()->AddArray(a);
  };
  add("occupancy", f.occupancy);
  add("colloid_occupancy", f.colloidOccupancy);
  img->GetCellData()->SetActiveScalars("occupancy");

  vtkFieldData* fd = img->GetFieldData();
  vtkseries::addTimeFieldData(fd, s, secondsPerTime_);
  vtkseries::addProvenanceFieldData(
      fd, s,
      "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; occupancy: area fraction "
      "of the cell covered by deposited discs (on a wall or connected to one); colloid_occupancy: by any disc; "
      "8 x 8 sub-points per cell");
  vtkNew<vtkXMLImageDataWriter> w;
  vtkseries::writeAtomic(w, img, path);
}

}  // namespace clogsim
