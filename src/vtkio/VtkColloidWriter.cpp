#include "vtkio/VtkColloidWriter.h"

#include <vtkCellArray.h>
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

namespace clogsim {

VtkColloidWriter::VtkColloidWriter(const Config& config)
    : interval_(config.output.vtkInterval),
      secondsPerTime_(config.output.secondsPerTime),
      dtMd_(config.solvent.dt / config.colloids.mdSteps),
      analysis_(Channel(config.box), config.colloids) {}

void VtkColloidWriter::begin(const State& s, const std::string& dir, bool restarted) {
  series_.begin(s, dir, restarted);
}

void VtkColloidWriter::afterStep(const State& s) {
  if (static_cast<std::int64_t>(s.step) % interval_ != 0) return;
  writeFile(s, series_.pathFor(s));
  series_.added(s);
}

void VtkColloidWriter::writeFile(const State& s, const std::string& path) const {
  const Colloids& c = s.colloids;
  const DepositSummary d = analysis_.analyse(c);
  const auto n = static_cast<vtkIdType>(c.size());
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, c.x[i], c.y[i], 0.0);
  grid->SetPoints(points);
  grid->Allocate(n);
  for (vtkIdType i = 0; i < n; ++i) grid->InsertNextCell(VTK_VERTEX, 1, &i);

  auto floats = [&](const char* name, int comps) {
    vtkNew<vtkFloatArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(n);
    grid->GetPointData()->AddArray(a);
    return a.GetPointer();
  };
  auto ints = [&](const char* name) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(n);
    grid->GetPointData()->AddArray(a);
    return a.GetPointer();
  };
  vtkFloatArray* radius = floats("radius", 1);
  vtkFloatArray* velocity = floats("velocity", 3);
  vtkFloatArray* force = floats("force", 3);
  vtkIntArray* state = ints("state");
  vtkIntArray* cluster = ints("cluster_id");
  vtkNew<vtkDoubleArray> attach;
  attach->SetName("attach_time");
  attach->SetNumberOfTuples(n);
  grid->GetPointData()->AddArray(attach);
  vtkIntArray* id = ints("id");
  for (vtkIdType i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    radius->SetValue(i, static_cast<float>(c.radius[k]));
    const float v[3] = {static_cast<float>(c.vx[k]), static_cast<float>(c.vy[k]), 0.0f};
    velocity->SetTypedTuple(i, v);
    const float f[3] = {static_cast<float>(c.fx[k]), static_cast<float>(c.fy[k]), 0.0f};
    force->SetTypedTuple(i, f);
    state->SetValue(i, static_cast<int>(d.state[k]));
    cluster->SetValue(i, static_cast<int>(c.id[static_cast<std::size_t>(d.cluster[k])]));
    attach->SetValue(i, c.attachStep[k] < 0 ? -1.0 : static_cast<double>(c.attachStep[k]) * dtMd_);
    id->SetValue(i, static_cast<int>(c.id[k]));
  }
  grid->GetPointData()->SetActiveScalars("radius");
  grid->GetPointData()->SetActiveVectors("velocity");

  vtkFieldData* fd = grid->GetFieldData();
  vtkseries::addTimeFieldData(fd, s, secondsPerTime_);
  vtkseries::addProvenanceFieldData(
      fd, s,
      "length a0 (SRD cell), time t0 = a0 sqrt(m/kT); TimeValue t0, PhysicalTime s; points: disc centres, a0; "
      "radius a0; velocity a0/t0; force kT/a0; state 0 free, 1 on a wall, 2 in a deposit connected to a wall; "
      "cluster_id: id of the cluster's first disc; attach_time t0 (-1: never stuck); id: insertion order");
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  vtkseries::writeAtomic(w, grid, path);
}

}  // namespace clogsim
