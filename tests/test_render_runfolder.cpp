// The run-folder readers of clogsim render (RunFolder.h) on files written
// here in the simulator's formats: the field's axis swap, the discs' arrays,
// coverage.csv rows, the config keys and the time labels.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "RunFolder.h"
#include "TestSupport.h"
#include "core/Files.h"

using namespace clogsim;
using namespace clogsim::render;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

TEST_CASE("run folder: a field file's image x is across the channel, y along it", "[render][runfolder]") {
  const fs::path dir = test::tempDir("runfolder-field");
  // 3 cells across (image x), 5 along (image y): speed = 10 * along + across.
  vtkNew<vtkImageData> img;
  img->SetDimensions(4, 6, 1);
  vtkNew<vtkFloatArray> speed;
  speed->SetName("speed");
  for (int along = 0; along < 5; ++along)
    for (int across = 0; across < 3; ++across) speed->InsertNextValue(static_cast<float>(10 * along + across));
  img->GetCellData()->AddArray(speed);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName((dir / "f.vti").string().c_str());
  w->SetInputData(img);
  REQUIRE(w->Write() == 1);
  const FlowField f = readSpeedField((dir / "f.vti").string());
  CHECK(f.nx == 5);  // along: the view's x
  CHECK(f.ny == 3);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) CHECK(f.values[static_cast<std::size_t>(i + 5 * j)] == Approx(10 * i + j));

  vtkNew<vtkImageData> noSpeed;
  noSpeed->SetDimensions(4, 6, 1);
  w->SetFileName((dir / "g.vti").string().c_str());
  w->SetInputData(noSpeed);
  REQUIRE(w->Write() == 1);
  CHECK_THROWS_WITH(readSpeedField((dir / "g.vti").string()), Contains("has no cell array 'speed'"));
  CHECK_THROWS_AS(readSpeedField((dir / "none.vti").string()), IoError);
}

TEST_CASE("run folder: discs keep position, radius and state, a file without radii takes the config's", "[render][runfolder]") {
  const fs::path dir = test::tempDir("runfolder-discs");
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> radius;
  vtkNew<vtkIntArray> state;
  radius->SetName("radius");
  state->SetName("state");
  const double xy[3][2] = {{1.5, 10.0}, {5.0, 20.0}, {30.0, 40.0}};
  for (int i = 0; i < 3; ++i) {
    const vtkIdType p = pts->InsertNextPoint(xy[i][0], xy[i][1], 0.0);
    g->InsertNextCell(VTK_VERTEX, 1, &p);
    radius->InsertNextValue(1.5f + static_cast<float>(i));
    state->InsertNextValue((i + 1) % 3);
  }
  g->SetPoints(pts);
  g->GetPointData()->AddArray(radius);
  g->GetPointData()->AddArray(state);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName((dir / "c.vtu").string().c_str());
  w->SetInputData(g);
  REQUIRE(w->Write() == 1);
  const DiscSet d = readDiscs((dir / "c.vtu").string(), 9.0);
  REQUIRE(d.size() == 3);
  CHECK(d.x[1] == 5.0);
  CHECK(d.y[1] == 20.0);
  CHECK(d.radius[2] == 3.5);
  CHECK(d.state[0] == 1);
  CHECK(d.state[2] == 0);
  g->GetPointData()->RemoveArray("radius");
  w->SetFileName((dir / "d.vtu").string().c_str());
  REQUIRE(w->Write() == 1);
  CHECK(readDiscs((dir / "d.vtu").string(), 1.25).radius[0] == 1.25);
}

TEST_CASE("run folder: coverage rows pair the walls by step, config keys, time labels", "[render][runfolder]") {
  const fs::path dir = test::tempDir("runfolder-coverage");
  std::ofstream(dir / "config.toml") << "# program: x\n\n[box]\nlx = 75  # a0\nly = 450  # a0\nwalls = true\n"
                                        "[solvent]\ndt = 0.05  # t0\n[output]\nseconds_per_time = 36  # s/t0\n";
  const RunInfo info = readRunInfo(dir.string());
  CHECK(info.lx == 75.0);
  CHECK(info.ly == 450.0);
  CHECK(info.dt == 0.05);
  CHECK(info.secondsPerTime == 36.0);
  CHECK(info.diameter == 3.0);  // not in the file: the default
  std::ofstream(dir / "coverage.csv") << "# program: x\n# fraction of each of 3 segments\nstep,wall,coverage...\n"
                                         "0,0,0,0,0\n0,1,0,0,0\n2000,0,0.5,0.25,0\n2000,1,0,0,1\n4000,0,1,0.5,0\n";
  const CoverageHistory h = readCoverage(dir.string(), info);
  REQUIRE(h.times.size() == 2);  // step 4000 has wall 0 only: a half-written pair is dropped
  CHECK(h.timeUnit == "h");
  CHECK(h.times[1] == Approx(2000 * 0.05 * 36 / 3600.0));
  CHECK(h.segments() == 3);
  CHECK(h.wall[0][1][1] == 0.25);
  CHECK(h.wall[1][1][2] == 1.0);
  std::ofstream(dir / "coverage.csv", std::ios::app) << "6000,0,0.5,x,0\n";
  CHECK_THROWS_WITH(readCoverage(dir.string(), info), Contains("line 9 coverage 'x' is not a number"));

  CHECK(timeLabel(1000.0, 36.0) == "t = 10 h");
  CHECK(timeLabel(1234.5, 0.0) == "t = 1234 t0");  // %.4g
  std::ofstream(dir / "config.toml") << "[box]\nlx = 75\n";
  CHECK_THROWS_WITH(readRunInfo(dir.string()), Contains("has no box.ly"));
}
