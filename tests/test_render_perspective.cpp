// The perspective view of a 3-D slot: a hand-made duct field (the series
// solution of a 12 x 60 x 8 duct, slowed in a band of rows) and a few
// hand-made spheres, written to a run folder as a 3-D run writes its field
// (and as the colloid side will write spheres.pvd), read back and drawn
// against a baseline; the same without the spheres, or with another layer,
// is caught. The spheres of a step are those saved at it or last before it.
#include <unistd.h>
#include <vtkCellType.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "HeadlessGL.h"
#include "ImageCompare.h"
#include "PerspectiveView.h"
#include "RenderTestSupport.h"
#include "RunFolder.h"
#include "TestSupport.h"
#include "geometry/DuctFlow.h"
#include "io/PvdIndex.h"
#include "vtkio/VtkSlotWriter.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

constexpr int kLx = 12, kLy = 60, kLz = 8;
constexpr double kForce = 0.01;

double ductSpeed(int ix, int iy, int iz) {
  return duct_flow::velocity(ix + 0.5, iz + 0.5, kLx, kLz, kForce, 1.0) * (iy >= 20 && iy < 26 ? 0.2 : 1.0);
}

void writeField(const fs::path& path, std::uint64_t step) {
  SlotFields f;
  f.nx = kLx, f.ny = kLy, f.nz = kLz, f.samples = 1;
  const std::size_t n = static_cast<std::size_t>(kLx) * kLy * kLz;
  for (auto* a : {&f.vx, &f.vy, &f.vz, &f.speed, &f.density, &f.temperature}) a->assign(n, 0.0);
  for (int iz = 0; iz < kLz; ++iz)
    for (int iy = 0; iy < kLy; ++iy)
      for (int ix = 0; ix < kLx; ++ix) {
        const std::size_t c = (static_cast<std::size_t>(iz) * kLy + iy) * kLx + ix;
        f.vy[c] = f.speed[c] = ductSpeed(ix, iy, iz);
        f.density[c] = 10.0;
        f.temperature[c] = 1.0;
      }
  Config config;
  config.box.lx = kLx, config.box.ly = kLy, config.box.lz = kLz;
  writeSlotFieldFile(f, config, step, path.string());
}

// Spheres of radius 1.5 above the mid-depth layer (it hides those below it):
// two free in the stream, one on the x = 0 wall, one on the z = Lz wall and
// a deposit of two grown from the latter.
struct Ball {
  double x, y, z;
  int state;
};
const std::vector<Ball> kBalls{{6.0, 12.0, 6.0, 0}, {4.0, 45.0, 6.2, 0}, {1.5, 30.0, 6.0, 1},
                               {8.0, 20.0, 6.5, 1}, {8.0, 22.9, 6.5, 2}, {5.4, 21.5, 6.5, 2}};

void writeSpheres(const fs::path& path) {
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> radius;
  vtkNew<vtkIntArray> state;
  radius->SetName("radius");
  state->SetName("state");
  for (const Ball& b : kBalls) {
    const vtkIdType p = pts->InsertNextPoint(b.x, b.y, b.z);
    g->InsertNextCell(VTK_VERTEX, 1, &p);
    radius->InsertNextValue(1.5f);
    state->InsertNextValue(b.state);
  }
  g->SetPoints(pts);
  g->GetPointData()->AddArray(radius);
  g->GetPointData()->AddArray(state);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.string().c_str());
  w->SetInputData(g);
  REQUIRE(w->Write() == 1);
}

// A 3-D run folder: fields at steps 100 and 200, spheres at step 50 only.
fs::path makeSlotRun(const std::string& name) {
  const fs::path run = test::tempDir(name);
  fs::create_directories(run / "fields");
  fs::create_directories(run / "spheres");
  std::ofstream(run / "config.toml") << "[box]\nlx = 12\nly = 60\nlz = 8\nx_boundary = \"walls\"\n"
                                        "z_boundary = \"walls\"\n[solvent]\ndt = 0.1\n";
  PvdIndex fields((run / "fields.pvd").string()), spheres((run / "spheres.pvd").string());
  for (std::uint64_t step : {100u, 200u}) {
    const std::string file = "fields/" + PvdIndex::fileName("fields", step, "vti");
    writeField(run / file, step);
    fields.add(step, 0.1 * static_cast<double>(step), file);
  }
  const std::string file = "spheres/" + PvdIndex::fileName("spheres", 50, "vtu");
  writeSpheres(run / file);
  spheres.add(50, 5.0, file);
  return run;
}

PerspectiveOptions fixedRange() {
  PerspectiveOptions o;
  o.valueMin = 0.0;
  o.valueMax = duct_flow::velocity(0.5 * kLx, 0.5 * kLz, kLx, kLz, kForce, 1.0);
  return o;
}

const char* kAnnotation = "t = 20 t0   slice z = 4.5 of 8 a0   step 200";

}  // namespace

TEST_CASE("perspective view of a 3-D slot matches its baseline - no spheres or another layer does not",
          "[render][perspective][image][srd3d]") {
  ::unsetenv("DISPLAY");
  const fs::path run = makeSlotRun("perspective-baseline");
  const std::vector<SeriesEntry> fields = readSeries(run.string(), "fields", "test");
  const std::vector<SeriesEntry> spheres = readSeries(run.string(), "spheres", "test");
  const SpeedVolume field = readSpeedVolume(fields.back().path);
  REQUIRE(field.nx == kLx);
  REQUIRE(field.ny == kLy);
  REQUIRE(field.nz == kLz);
  CHECK(field.at(3, 22, 5) == Approx(ductSpeed(3, 22, 5)).epsilon(1e-6));
  // The spheres of step 200 are those of step 50, the last saved before it; none before 50.
  CHECK(entryAtOrBefore(spheres, 49) == nullptr);
  REQUIRE(entryAtOrBefore(spheres, 200) == &spheres.front());
  const SphereSet balls = readSpheres(spheres.front().path, 1.0);
  REQUIRE(balls.size() == kBalls.size());
  CHECK(balls.z[3] == Approx(6.5));
  CHECK(balls.discs.radius[0] == Approx(1.5));
  CHECK(balls.discs.state[4] == 2);

  OffscreenContext context(test::kBaselineWidth, test::kBaselineHeight);
  PerspectiveView view(context, fixedRange());
  const auto image = view.render(field, balls, kAnnotation);
  const BaselineResult r = test::baselines().compare(image, "perspective_view_slot");
  INFO(r.message);
  CHECK(r.passed);
  // Drawing again gives the same pixels.
  CHECK(compareImages(view.render(field, balls, kAnnotation), image).error == 0.0);

  const double maxError = test::baselines().maxError;
  const ImageComparison bare = compareImages(view.render(field, SphereSet{}, kAnnotation), image);
  INFO("without the spheres: error " << bare.error);
  CHECK_FALSE(bare.within(maxError));
  PerspectiveOptions low = fixedRange();
  low.sliceZ = 0;
  PerspectiveView wallLayer(context, low);
  const ImageComparison other = compareImages(wallLayer.render(field, balls, kAnnotation), image);
  INFO("the layer at the wall: error " << other.error);
  CHECK_FALSE(other.within(maxError));
}

TEST_CASE("perspective view refuses a mis-sized field, a layer outside the depth and a bad sphere set",
          "[render][perspective][srd3d]") {
  ::unsetenv("DISPLAY");
  OffscreenContext context(320, 180);
  CHECK_THROWS_WITH(PerspectiveView(context,
                                    [] {
                                      PerspectiveOptions o;
                                      o.colourMap = "jet";
                                      return o;
                                    }()),
                    Contains("unknown colour map 'jet'"));
  SpeedVolume field;
  field.nx = 4, field.ny = 10, field.nz = 3;
  field.values.assign(4 * 10 * 3, 0.05);
  PerspectiveView view(context);
  SphereSet spheres;
  spheres.add(2.0, 5.0, 1.5, 1.0, DiscState::Free);
  CHECK_NOTHROW(view.render(field, spheres, ""));
  spheres.z.pop_back();
  CHECK_THROWS_WITH(view.render(field, spheres, ""), Contains("1 spheres and 0 depths"));
  PerspectiveOptions deep;
  deep.sliceZ = 3;
  PerspectiveView tooDeep(context, deep);
  CHECK_THROWS_WITH(tooDeep.render(field, SphereSet{}, ""),
                    Contains("--slice-z 3 is outside the slot's depth"));
  field.values.pop_back();
  CHECK_THROWS_WITH(view.render(field, SphereSet{}, ""), Contains("4 x 10 x 3 cells has 119 values"));
}
