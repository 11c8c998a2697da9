#include "vtkio/VtkSlotWriter.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <vector>

#include "core/Files.h"
#include "io/ConfigFile.h"
#include "vtkio/VtkSeries.h"

namespace clogsim {
void writeSlotFieldFile(const SlotFields& f, const Config& config, std::uint64_t step, const std::string& path) {
  vtkNew<vtkImageData> img;
  img->SetExtent(0, f.nx, f.row0, f.row0 + f.ny, f.layer0, f.layer0 + f.nz);  // a piece: its place in the slot
  img->SetOrigin(0.0, 0.0, 0.0);
  img->SetSpacing(1.0, 1.0, 1.0);
  vtkseries::addCellArray(img, "velocity", {&f.vx, &f.vy, &f.vz});
  vtkseries::addCellArray(img, "speed", {&f.speed});
  vtkseries::addCellArray(img, "density", {&f.density});
  vtkseries::addCellArray(img, "temperature", {&f.temperature});
  img->GetCellData()->SetActiveVectors("velocity");
  img->GetCellData()->SetActiveScalars("speed");
  vtkFieldData* fd = img->GetFieldData();
  vtkseries::addFieldDouble(fd, "TimeValue", static_cast<double>(step) * config.solvent.dt);
  vtkseries::addFieldDouble(fd, "Step", static_cast<double>(step));
  vtkseries::addFieldDouble(fd, "Samples", static_cast<double>(f.samples));
  vtkseries::addFieldString(fd, "Program", versionString());
  vtkseries::addFieldString(fd, "Config", toToml(config));
  vtkseries::addFieldString(fd, "Units",
                            "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0; velocity, speed a0/t0; "
                            "density particles/a0^3; temperature kT; cell data averaged over Samples samples since "
                            "the previous file");
  vtkNew<vtkXMLImageDataWriter> w;
  vtkseries::writeAtomic(w, img, path);
}

std::string slotPvti(const Config& config, const std::vector<SlotFieldRegion>& pieces, std::uint64_t step) {
  std::vector<vtkseries::Extent> extents;
  for (const SlotFieldRegion& p : pieces)
    extents.push_back({0, config.box.lx, p.row0, p.row0 + p.rows, p.layer0, p.layer0 + p.layers});
  return vtkseries::pvtiText({0, config.box.lx, 0, config.box.ly, 0, config.box.lz},
                             {{"velocity", 3}, {"speed", 1}, {"density", 1}, {"temperature", 1}}, extents, "fields",
                             step);
}

}  // namespace clogsim
