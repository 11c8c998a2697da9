// The colloid and deposit-map VTK series: the deposit map's areas
// by hand, and the .vtu / .vti read back with VTK's XML readers.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "TestSupport.h"
#include "deposits/DepositMap.h"
#include "vtkio/VtkColloidWriter.h"
#include "vtkio/VtkDepositWriter.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

DepositSummary allFree(std::size_t n) {
  DepositSummary d;
  d.state.assign(n, DepositState::Free);
  return d;
}

// 20 x 30 capillary, sticky walls, three discs of diameter 3: one stuck to the
// wall at x = 0, one bonded to it (centre distance 3.1 < the bond distance),
// one free in the middle.
State threeDiscs() {
  State s;
  s.config = test::smallConfig(20, 30, XBoundary::Walls);
  s.config.colloids.count = 3;
  validate(s.config);
  s.step = 250;
  Colloids& c = s.colloids;
  c.add(1.6, 10.0, 30.0, 1.5);
  c.add(4.7, 10.0, 30.0, 1.5);
  c.add(10.0, 22.0, 30.0, 1.5);
  c.state[0] = ColloidState::Wall;
  c.attachStep[0] = 1234;
  c.vx[2] = 0.25;
  c.vy[2] = -0.5;
  c.fx[1] = 3.0;
  c.fy[1] = -4.0;
  return s;
}

}  // namespace

TEST_CASE("deposit map: a disc's area over the cells, deposited or not, also across the periodic edge",
          "[vtk][deposits]") {
  Box box;
  box.lx = 10;
  box.ly = 12;
  box.xBoundary = XBoundary::Walls;
  const DepositMap map{Channel(box)};
  const double area = 3.14159265358979 * 1.5 * 1.5;
  for (double y : {4.7, 0.3, 11.9}) {  // the last two straddle y = 0 = Ly
    INFO("y = " << y);
    Colloids c;
    c.add(5.3, y, 30.0, 1.5);
    DepositMapFields f = map.compute(c, allFree(1));
    REQUIRE(f.nx == 10);
    REQUIRE(f.ny == 12);
    REQUIRE(f.colloidOccupancy.size() == 120);
    CHECK(sum(f.colloidOccupancy) == Approx(area).epsilon(0.03));
    CHECK(sum(f.occupancy) == 0.0);
    for (double v : f.colloidOccupancy) CHECK((v >= 0.0 && v <= 1.0));
    DepositSummary d = allFree(1);
    d.state[0] = DepositState::InDeposit;
    f = map.compute(c, d);
    CHECK(f.occupancy == f.colloidOccupancy);
  }
  // The cell under the centre of a disc is fully covered; two overlapping discs count once.
  Colloids c;
  c.add(5.5, 5.5, 30.0, 1.5);
  c.add(5.5, 5.5, 30.0, 1.5);
  const DepositMapFields f = map.compute(c, allFree(2));
  CHECK(f.colloidOccupancy[5 * 10 + 5] == 1.0);
  CHECK(sum(f.colloidOccupancy) == Approx(area).epsilon(0.03));
}

TEST_CASE("colloid .vtu: one vertex per disc with the documented point arrays and values", "[vtk][colloids]") {
  State s = threeDiscs();
  s.config.output.secondsPerTime = 2.0;
  const fs::path path = fs::path(test::tempDir("vtk-colloids")) / "c.vtu";
  VtkColloidWriter(s.config).writeFile(s, path.string());
  REQUIRE(fs::exists(path));
  for (const auto& e : fs::directory_iterator(path.parent_path()))
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);

  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  REQUIRE(g->GetNumberOfPoints() == 3);
  REQUIRE(g->GetNumberOfCells() == 3);
  for (vtkIdType i = 0; i < 3; ++i) CHECK(g->GetCellType(i) == VTK_VERTEX);
  double p[3];
  g->GetPoint(1, p);
  CHECK(p[0] == 4.7);  // float64 points: exact
  CHECK(p[1] == 10.0);
  CHECK(p[2] == 0.0);
  vtkPointData* pd = g->GetPointData();
  auto array = [&](const char* name, int comps) {
    vtkDataArray* a = pd->GetArray(name);
    INFO("array " << name);
    REQUIRE(a != nullptr);
    CHECK(a->GetNumberOfComponents() == comps);
    CHECK(a->GetNumberOfTuples() == 3);
    return a;
  };
  CHECK(pd->GetNumberOfArrays() == 7);
  CHECK(array("radius", 1)->GetComponent(0, 0) == 1.5);
  vtkDataArray* v = array("velocity", 3);
  CHECK(v->GetComponent(2, 0) == 0.25);
  CHECK(v->GetComponent(2, 1) == -0.5);
  CHECK(v->GetComponent(2, 2) == 0.0);
  vtkDataArray* f = array("force", 3);
  CHECK(f->GetComponent(1, 0) == 3.0);
  CHECK(f->GetComponent(1, 1) == -4.0);
  vtkDataArray* state = array("state", 1);
  CHECK(state->GetComponent(0, 0) == 1);  // on the wall
  CHECK(state->GetComponent(1, 0) == 2);  // bonded to it: in a deposit
  CHECK(state->GetComponent(2, 0) == 0);  // free
  vtkDataArray* cluster = array("cluster_id", 1);
  CHECK(cluster->GetComponent(0, 0) == 0);
  CHECK(cluster->GetComponent(1, 0) == 0);
  CHECK(cluster->GetComponent(2, 0) == 2);
  vtkDataArray* attach = array("attach_time", 1);
  CHECK(attach->GetComponent(0, 0) == Approx(1234 * s.config.solvent.dt / s.config.colloids.mdSteps));
  CHECK(attach->GetComponent(1, 0) == -1.0);
  CHECK(array("id", 1)->GetComponent(2, 0) == 2);
  vtkFieldData* fd = g->GetFieldData();
  REQUIRE(fd->GetArray("TimeValue") != nullptr);
  CHECK(fd->GetArray("TimeValue")->GetComponent(0, 0) == Approx(s.time()));
  CHECK(fd->GetArray("Step")->GetComponent(0, 0) == 250);
  CHECK(fd->GetArray("PhysicalTime")->GetComponent(0, 0) == Approx(2.0 * s.time()));
  for (const char* name : {"Program", "Config", "Units"}) CHECK(fd->GetAbstractArray(name) != nullptr);
}

TEST_CASE("deposit .vti: Lx x Ly cells with occupancy and colloid_occupancy", "[vtk][deposits]") {
  const State s = threeDiscs();
  const fs::path path = fs::path(test::tempDir("vtk-deposits")) / "d.vti";
  VtkDepositWriter(s.config).writeFile(s, path.string());
  vtkNew<vtkXMLImageDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  REQUIRE(img->GetNumberOfCells() == 20 * 30);
  double b[6];
  img->GetBounds(b);
  CHECK(b[1] == 20.0);
  CHECK(b[3] == 30.0);
  vtkDataArray* occ = img->GetCellData()->GetArray("occupancy");
  vtkDataArray* all = img->GetCellData()->GetArray("colloid_occupancy");
  REQUIRE(occ != nullptr);
  REQUIRE(all != nullptr);
  double so = 0, sa = 0;
  for (vtkIdType i = 0; i < occ->GetNumberOfTuples(); ++i) {
    so += occ->GetComponent(i, 0);
    sa += all->GetComponent(i, 0);
  }
  const double area = 3.14159265358979 * 1.5 * 1.5;
  CHECK(so == Approx(2 * area).epsilon(0.03));  // the stuck disc and the one bonded to it
  CHECK(sa == Approx(3 * area).epsilon(0.03));
  CHECK(img->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0) == Approx(s.time()));
  CHECK(std::isnan(img->GetFieldData()->GetArray("PhysicalTime")->GetComponent(0, 0)));
}
