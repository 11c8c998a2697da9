// clogsim render end to end on a tiny hand-made run folder (written here with
// VTK's XML writers, in the simulator's format: fields.pvd + .vti, colloids.pvd
// + .vtu, coverage.csv, config.toml), and its errors: one line each.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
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
#include <iterator>

#include "ImageIO.h"
#include "RenderViewScene.h"
#include "TestSupport.h"
#include "io/PvdIndex.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

void addTime(vtkFieldData* fd, double t, double spt) {
  vtkNew<vtkDoubleArray> a;
  a->SetName("TimeValue");
  a->InsertNextValue(t);
  fd->AddArray(a);
  vtkNew<vtkDoubleArray> p;
  p->SetName("PhysicalTime_s");
  p->InsertNextValue(t * spt);
  fd->AddArray(p);
}

// Fields as VtkFieldWriter writes them: image x across (20 cells), image y along (80).
void writeField(const fs::path& path, double t) {
  const render::FlowField f = test::sceneField();
  vtkNew<vtkImageData> img;
  img->SetDimensions(f.ny + 1, f.nx + 1, 1);
  vtkNew<vtkFloatArray> speed, vel, density;
  speed->SetName("speed");
  vel->SetName("velocity");
  vel->SetNumberOfComponents(3);
  density->SetName("density");
  for (int i = 0; i < f.nx; ++i)      // along: image y
    for (int j = 0; j < f.ny; ++j) {  // across: image x
      const double v = f.values[static_cast<std::size_t>(i + f.nx * j)];
      speed->InsertNextValue(static_cast<float>(v));
      vel->InsertNextTuple3(0.0, v, 0.0);
      density->InsertNextValue(5.0f);
    }
  img->GetCellData()->AddArray(vel);
  img->GetCellData()->AddArray(speed);
  img->GetCellData()->AddArray(density);
  addTime(img->GetFieldData(), t, 0.5);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetFileName(path.string().c_str());
  w->SetInputData(img);
  REQUIRE(w->Write() == 1);
}

void writeColloids(const fs::path& path, double t, double shift) {
  const render::DiscSet d = test::sceneDiscs();
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> radius;
  vtkNew<vtkIntArray> state, id;
  radius->SetName("radius");
  state->SetName("state");
  id->SetName("id");
  for (std::size_t i = 0; i < d.size(); ++i) {
    const bool free = d.state[i] == 0;
    double y = d.y[i] + (free ? shift : 0.0);
    y -= test::kSceneLy * std::floor(y / test::kSceneLy);
    const vtkIdType p = pts->InsertNextPoint(d.x[i], y, 0.0);
    g->InsertNextCell(VTK_VERTEX, 1, &p);
    radius->InsertNextValue(d.radius[i]);
    state->InsertNextValue(d.state[i]);
    id->InsertNextValue(static_cast<int>(i));
  }
  g->SetPoints(pts);
  g->GetPointData()->AddArray(radius);
  g->GetPointData()->AddArray(state);
  g->GetPointData()->AddArray(id);
  addTime(g->GetFieldData(), t, 0.5);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.string().c_str());
  w->SetInputData(g);
  REQUIRE(w->Write() == 1);
}

// Three saved steps (0, 1000, 2000; dt 0.1) of everything.
fs::path makeRun(const std::string& name) {
  const fs::path run = test::tempDir(name);
  fs::create_directories(run / "fields");
  fs::create_directories(run / "colloids");
  std::ofstream(run / "config.toml")
      << "# program: test\n\n[box]\nlx = 20  # a0\nly = 80  # a0\n[solvent]\ndt = 0.1  # t0\n"
         "[output]\nseconds_per_time = 0.5  # s/t0\n[colloids]\ndiameter = 3  # a0\n";
  PvdIndex fields((run / "fields.pvd").string()), colloids((run / "colloids.pvd").string());
  for (int k = 0; k < 3; ++k) {
    const std::uint64_t step = 1000u * k;
    const double t = 100.0 * k;
    const std::string fv = "fields/" + PvdIndex::fileName("fields", step, "vti");
    const std::string cv = "colloids/" + PvdIndex::fileName("colloids", step, "vtu");
    writeField(run / fv, t);
    writeColloids(run / cv, t, 6.0 * k);
    fields.add(step, t, fv);
    colloids.add(step, t, cv);
  }
  std::ofstream(run / "timeseries.csv") << "# time: t0\nstep,time,time_h,mean_vy,k_over_k0\n0,0,0,0.1,1\n"
                                           "1000,100,0.0139,0.095,0.95\n2000,200,0.0278,0.09,0.9\n";
  std::ofstream cov(run / "coverage.csv");
  cov << "# program: test\n# fraction of each of 16 segments along y covered\nstep,wall,coverage...\n";
  const render::CoverageHistory h = test::sceneCoverage();
  for (std::size_t k = 0; k < h.times.size(); ++k)
    for (int w = 0; w < 2; ++w) {
      cov << 5000 * k << "," << w;
      for (double v : h.wall[w][k]) cov << "," << v;
      cov << "\n";
    }
  return run;
}

// A real 3-D slot run of 8 x 24 x 6 cells, fields saved at steps 100 and 200 (under a second).
bool runTinySlot(const std::string& run) {
  const std::string args =
      "run -q --set box.lx=8 --set box.ly=24 --set box.lz=6 --set solvent.density=10 "
      "--set flow.mean_velocity=0.1 --set run.steps=200 --set output.vtk_interval=100 "
      "--set output.field_sample_interval=10 --overwrite -o ";
  return test::runClogsim(args + run) == 0;
}

int width(const fs::path& png) {
  int dims[3];
  render::readPng(png.string())->GetDimensions(dims);
  return dims[0];
}

}  // namespace

TEST_CASE("clogsim render draws every view of a run folder", "[render][cli][views]") {
  const fs::path run = makeRun("render-views");
  std::string out, err;
  for (const char* view : {"flow", "microscope", "deposits", "montage"}) {
    INFO(view);
    REQUIRE(test::runClogsim("render " + run.string() + " --view " + view + " --width 640 --height 360", &out,
                             &err) == 0);
    CHECK(width(run / (std::string(view) + ".png")) == 640);
  }
  CHECK(out.find("montage.png: 3 times") != std::string::npos);
  REQUIRE(test::runClogsim("render " + run.string() +
                               " --view microscope --step 1000 --window-start 10 --window-length 40 "
                               "--grain 0.02 -o " +
                               (run / "m1000.png").string(),
                           &out, &err) == 0);
  CHECK(out.find("step 1000") != std::string::npos);
  CHECK(fs::exists(run / "m1000.png"));
  REQUIRE(test::runClogsim("render " + run.string() + " --view flow --all --width 320 --height 180", &out,
                           &err) == 0);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(run / "frames_flow")) frames += e.path().extension() == ".png";
  CHECK(frames == 3);
  CHECK(fs::exists(run / "frames_flow" / "frame_000000002000.png"));
  // The frames are what clogsim movie takes.
  REQUIRE(test::runClogsim("movie -q " + (run / "frames_flow").string() + " --fps 3", &out, &err) == 0);
  CHECK(out.find("3 frames, 320x180") != std::string::npos);
  CHECK(test::runClogsim("render --help", &out) == 0);
  CHECK(out.find("--view") != std::string::npos);
}

TEST_CASE("clogsim render: a missing series, an unknown view, an unsaved step are one line each",
          "[render][cli][views]") {
  const fs::path run = makeRun("render-errors");
  std::string err;
  auto fails = [&](const std::string& args, const std::string& expected) {
    INFO(args);
    CHECK(test::runClogsim("render " + args, nullptr, &err) != 0);
    INFO(err);
    CHECK(lines(err) == 1);
    CHECK(err.find("clogsim: error: ") == 0);
    CHECK(err.find(expected) != std::string::npos);
  };
  fails(run.string() + " --view tomography",
        "unknown view 'tomography' (choose flow, microscope, deposits, montage or perspective)");
  fails(run.string() + " --view microscope --step 1500",
        "step 1500 was not saved in colloids.pvd (saved: 0, 1000, 2000)");
  fails(run.string() + " --view deposits --all", "covers the whole run");
  fails(run.string() + " --view montage --window-start 70 --window-length 20", "is not inside the capillary");
  fails((run / "nowhere").string(), "does not exist");

  // A solvent-only run: no colloid series, no coverage.
  const fs::path bare = test::tempDir("render-bare");
  fs::copy_file(run / "config.toml", bare / "config.toml");
  fails(bare.string() + " --view microscope",
        "has no colloids.pvd (the microscope view needs the colloid series");
  fails(bare.string() + " --view montage", "has no colloids.pvd");
  fails(bare.string() + " --view deposits", "has no coverage.csv");
  fails(bare.string() + " --view flow", "has no fields.pvd (the flow view needs the solvent field series");
  fs::remove(bare / "config.toml");
  fails(bare.string(), "config.toml': no such file");
  // A .pvd that names a file which is not there.
  fs::remove(run / "colloids" / PvdIndex::fileName("colloids", 2000, "vtu"));
  fails(run.string() + " --view microscope", "no such file");
  CHECK_FALSE(fs::exists(run / "microscope.png"));
  // A damaged file (cut short, as by a full disc) or one that is not VTK at all.
  const fs::path vtu = run / "colloids" / PvdIndex::fileName("colloids", 1000, "vtu");
  std::string text;
  {
    std::ifstream in(vtu, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(vtu, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  fails(run.string() + " --view microscope --step 1000", "is damaged or not a VTK XML file");
  std::ofstream(vtu, std::ios::trunc) << "not xml";
  fails(run.string() + " --view flow --step 1000", "is damaged or not a VTK XML file");
  std::ofstream(run / "fields" / PvdIndex::fileName("fields", 0, "vti"), std::ios::trunc) << "not xml";
  fails(run.string() + " --view flow --step 0", "fields_000000000000.vti' is damaged");
}

TEST_CASE("clogsim render --view flow of a 3-D slot run: the mid-depth slice, or --slice-z", "[render][cli][srd3d]") {
  ::unsetenv("DISPLAY");
  const std::string dir = test::tempDir("slot-render");
  REQUIRE(runTinySlot(dir + "/run"));
  std::string out, err;
  CHECK(test::runClogsim("render " + dir + "/run --view flow -o " + dir + "/mid.png", &out, nullptr) == 0);
  CHECK(out.find("wrote " + dir + "/mid.png (step 200)") != std::string::npos);
  CHECK(test::runClogsim("render " + dir + "/run --view flow --slice-z 0 -o " + dir + "/wall.png") == 0);
  CHECK(std::filesystem::exists(dir + "/mid.png"));
  CHECK(std::filesystem::exists(dir + "/wall.png"));
  CHECK(test::runClogsim("render " + dir + "/run --view flow --slice-z 6 -o " + dir + "/bad.png", nullptr, &err) != 0);
  CHECK(err.find("--slice-z 6 is outside the slot's depth (cell layers 0 to 5)") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/bad.png"));
}

TEST_CASE(
    "clogsim render --view perspective of a 3-D slot run: one step, every step for a movie, refused on 2-D",
    "[render][cli][srd3d][perspective]") {
  ::unsetenv("DISPLAY");
  const std::string dir = test::tempDir("slot-perspective");
  REQUIRE(runTinySlot(dir + "/run"));
  std::string out, err;
  CHECK(test::runClogsim("render " + dir + "/run --view perspective --width 640 --height 360", &out, &err) ==
        0);
  INFO(err);
  CHECK(out.find("wrote " + dir + "/run/perspective.png (step 200)") != std::string::npos);
  CHECK(width(dir + "/run/perspective.png") == 640);
  CHECK(test::runClogsim("render " + dir + "/run --view perspective --slice-z 0 --step 100 -o " + dir +
                         "/low.png") == 0);
  CHECK(fs::exists(dir + "/low.png"));
  CHECK(test::runClogsim("render " + dir + "/run --view perspective --slice-z 6 -o " + dir + "/bad.png",
                         nullptr, &err) != 0);
  CHECK(err.find("--slice-z 6 is outside the slot's depth (cell layers 0 to 5)") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/bad.png"));
  // One frame per saved field, which clogsim movie encodes.
  REQUIRE(test::runClogsim("render " + dir + "/run --view perspective --all --width 320 --height 180",
                           &out) == 0);
  CHECK(fs::exists(dir + "/run/frames_perspective/frame_000000000100.png"));
  CHECK(fs::exists(dir + "/run/frames_perspective/frame_000000000200.png"));
  REQUIRE(test::runClogsim("movie -q " + dir + "/run/frames_perspective --fps 2", &out) == 0);
  CHECK(out.find("2 frames, 320x180") != std::string::npos);

  // A 2-D run has no depth to show.
  const fs::path flat = makeRun("perspective-2d");
  CHECK(test::runClogsim("render " + flat.string() + " --view perspective", nullptr, &err) != 0);
  CHECK(lines(err) == 1);
  CHECK(err.find("clogsim: error: --view perspective needs a 3-D run (box.lz > 0; this run is 2-D)") == 0);
  CHECK_FALSE(fs::exists(flat / "perspective.png"));
}
