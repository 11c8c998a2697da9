#include "vtkio/VtkSphereWriter.h"

#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "core/Files.h"
#include "io/ConfigFile.h"
#include "vtkio/VtkSeries.h"

namespace clogsim {

void writeSphereFile(const Spheres& s, const SphereDepositSummary& d, const Config& config, std::uint64_t step,
                     const std::string& path) {
  const auto n = static_cast<vtkIdType>(s.size());
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, s.x[i], s.y[i], s.z[i]);
  grid->SetPoints(points);
  grid->Allocate(n);
  for (vtkIdType i = 0; i < n; ++i) grid->InsertNextCell(VTK_VERTEX, 1, &i);
  auto add = [&](auto* a, const char* name, int comps) {
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(n);
    grid->GetPointData()->AddArray(a);
    return a;
  };
  vtkNew<vtkFloatArray> radius, velocity, force;
  vtkNew<vtkIntArray> state, cluster, id;
  vtkNew<vtkDoubleArray> attach;
  add(radius.GetPointer(), "radius", 1);
  add(velocity.GetPointer(), "velocity", 3);
  add(force.GetPointer(), "force", 3);
  add(state.GetPointer(), "state", 1);
  add(cluster.GetPointer(), "cluster_id", 1);
  add(attach.GetPointer(), "attach_time", 1);
  add(id.GetPointer(), "id", 1);
  const double dtMd = config.solvent.dt / config.colloids.mdSteps;
  for (vtkIdType i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    radius->SetValue(i, static_cast<float>(s.radius[k]));
    const float v[3] = {static_cast<float>(s.vx[k]), static_cast<float>(s.vy[k]), static_cast<float>(s.vz[k])};
    velocity->SetTypedTuple(i, v);
    const float f[3] = {static_cast<float>(s.fx[k]), static_cast<float>(s.fy[k]), static_cast<float>(s.fz[k])};
    force->SetTypedTuple(i, f);
    state->SetValue(i, static_cast<int>(d.state[k]));
    cluster->SetValue(i, static_cast<int>(s.id[static_cast<std::size_t>(d.cluster[k])]));
    attach->SetValue(i, s.attachStep[k] < 0 ? -1.0 : static_cast<double>(s.attachStep[k]) * dtMd);
    id->SetValue(i, static_cast<int>(s.id[k]));
  }
  grid->GetPointData()->SetActiveScalars("radius");
  grid->GetPointData()->SetActiveVectors("velocity");
  vtkFieldData* fd = grid->GetFieldData();
  vtkseries::addFieldDouble(fd, "TimeValue", static_cast<double>(step) * config.solvent.dt);
  vtkseries::addFieldDouble(fd, "Step", static_cast<double>(step));
  vtkseries::addFieldString(fd, "Program", versionString());
  vtkseries::addFieldString(fd, "Config", toToml(config));
  vtkseries::addFieldString(fd, "Units",
                            "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0; points: sphere centres, a0; "
                            "radius a0; velocity a0/t0; force kT/a0; state 0 free, 1 on a wall, 2 in a deposit connected to a wall; "
                            "cluster_id: id of the cluster's first sphere; attach_time t0 (-1: "
                            "never stuck); id: insertion order");
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  vtkseries::writeAtomic(w, grid, path);
}

}  // namespace clogsim
