// ParaView's views of a run drawn by the rules of `clogsim render --view
// flow` (pipelines/paraview/clogsim_style.py), under xvfb-run as ParaView's
// X-only build needs: the frame pipelines/catalyst/view.py renders in situ,
// and the flow and deposit views of pipelines/paraview/study_views.py on the
// same run folder afterwards. Each against a 640 x 360 baseline; the in situ
// and the after-the-run flow views must also agree with each other below the
// annotation (which only the second has k/k0 in).
#include <sys/wait.h>
#include <unistd.h>
#include <vtkImageData.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "ImageIO.h"
#include "RenderTestSupport.h"
#include "TestSupport.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

// xvfb-run's default server arguments made pvbatch abort creating its GLX
// window; these did not. -n: a server number of this process's own, so that
// tests running at once do not race for :99.
std::string xvfbRun() {
  return "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800) +
         " -s '-screen 0 1920x1080x24 +extension GLX' ";
}

// Pixels differing by more than 16 levels in a channel, in the rows below the top `skip` fraction.
int differingPixels(vtkImageData* a, vtkImageData* b, double skip) {
  int dims[3];
  a->GetDimensions(dims);
  int n = 0;
  for (int y = 0; y < static_cast<int>(dims[1] * (1.0 - skip)); ++y)  // row 0 at the bottom
    for (int x = 0; x < dims[0]; ++x) {
      const auto* p = static_cast<const unsigned char*>(a->GetScalarPointer(x, y, 0));
      const auto* q = static_cast<const unsigned char*>(b->GetScalarPointer(x, y, 0));
      for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - q[c]) > 16) {
          ++n;
          break;
        }
    }
  return n;
}

// clogsim with `args` under `prefix` (environment and wrapper); stderr into `err`.
int runWrapped(const std::string& prefix, const std::string& args, const std::string& dir, std::string& err) {
  const std::string cmd = prefix + CLOGSIM_BINARY " " + args + " >" + dir + "/out 2>" + dir + "/err </dev/null";
  const int status = std::system(cmd.c_str());
  err = test::readText(dir + "/err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("ParaView flow views (Catalyst view.py in situ, study_views.py after the run) match their baselines",
          "[catalyst][render][image]") {
  const std::string dir = test::tempDir("catalyst-views");
  const std::string run = dir + "/run";
  std::string err;
  // A colloid run with deposits; view.py draws steps 100 and 200.
  const int rc = runWrapped(
      "env -u DISPLAY CLOGSIM_VIEW_SIZE=640x360 " + xvfbRun(),
      "run -q --set box.lx=20 --set box.ly=90 --set colloids.count=14 --set colloids.insert_gap=0.05 "
      "--set run.seed=3 --set flow.mean_velocity=0.1 --set run.steps=200 --set output.vtk_interval=100 "
      "--set output.catalyst_interval=100 --catalyst " CLOGSIM_SOURCE_DIR "/pipelines/catalyst/view.py -o " + run,
      dir, err);
  INFO(err);
  REQUIRE(rc == 0);
  const std::string frame = run + "/catalyst/view/frame_000000000200.png";
  REQUIRE(fs::exists(frame));
  CHECK(fs::exists(run + "/catalyst/view/frame_000000000100.png"));
  const auto inSitu = render::readPng(frame);
  render::BaselineResult r = test::baselines().compare(inSitu, "catalyst_view_flow");
  INFO(r.message);
  CHECK(r.passed);

  const std::string views = dir + "/views";
  const std::string cmd = "env -u DISPLAY " + xvfbRun() + "pvbatch " CLOGSIM_SOURCE_DIR
                          "/pipelines/paraview/study_views.py " + run + " --save " + views +
                          " --size 640x360 >" + dir + "/pvbatch.log 2>&1";
  // ParaView under Xvfb now and then aborts while it creates its GLX window
  // (SIGABRT before the script runs, more often on a loaded machine): that
  // start is tried up to three times; any other failure counts at once.
  int status = 0;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    status = std::system(cmd.c_str());
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGABRT)) break;
    WARN("pvbatch aborted at start under Xvfb (attempt " << attempt << ")");
  }
  INFO(test::readText(dir + "/pvbatch.log"));
  REQUIRE(status == 0);
  const auto after = render::readPng(views + "/flow_colloids.png");
  r = test::baselines().compare(after, "paraview_study_flow");
  INFO(r.message);
  CHECK(r.passed);
  r = test::baselines().compare(render::readPng(views + "/deposits.png"), "paraview_study_deposits");
  INFO(r.message);
  CHECK(r.passed);
  // One set of rules: the same picture below the annotation line.
  CHECK(differingPixels(inSitu, after, 0.15) < 200);
}
