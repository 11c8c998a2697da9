// clogsim run --catalyst with bad scripts: a missing one, a Python error at
// import and later in a run, a channel the run does not have, rendering with
// no X server. Each is one "clogsim: error:" line naming the script and the
// line, with a non-zero exit; a run stopped half-way keeps what it wrote (time
// series, VTK series, checkpoints) and continues from its checkpoint.
// And Catalyst Live: pvpython connects as the GUI does and gets the channels.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>

#include "TestSupport.h"

using namespace clogsim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

const std::string kRun =
    "run -q --set box.lx=10 --set box.ly=40 --set colloids.count=4 --set colloids.insert_gap=0.05 "
    "--set solvent.body_force=0.001 --set run.steps=200 --set output.vtk_interval=50 "
    "--set output.checkpoint_interval=50 --set output.catalyst_interval=50 --overwrite ";

std::string script(const std::string& dir, const std::string& name, const std::string& body) {
  const std::string path = dir + "/" + name;
  test::writeText(path, "# script-version: 2\nfrom paraview.simple import *\n" + body);
  return path;
}

}  // namespace

TEST_CASE("catalyst: bad scripts stop the run with one line naming the script and its line",
          "[catalyst][cli]") {
  ::unsetenv("DISPLAY");
  const std::string dir = test::tempDir("catalyst-bad");
  std::string err;

  // Missing: refused before anything is written.
  CHECK(test::runClogsim(kRun + "--catalyst " + dir + "/nowhere.py -o " + dir + "/missing", nullptr, &err) == 2);
  CHECK_THAT(err, StartsWith("clogsim: error: --catalyst: no such script '" + dir + "/nowhere.py'"));
  CHECK(test::lineCount(err) == 1);
  CHECK_FALSE(fs::exists(dir + "/missing"));

  // A syntax error: found before the first step, with its line.
  const std::string syntax = script(dir, "syntax.py", "x = (1,\ny = 2\n");
  CHECK(test::runClogsim(kRun + "--catalyst " + syntax + " -o " + dir + "/syntax", nullptr, &err) == 2);
  CHECK_THAT(err, StartsWith("clogsim: error: catalyst script '" + syntax + "', line 3: SyntaxError: "));
  CHECK_THAT(err, Contains(dir + "/syntax/catalyst.log"));
  CHECK(test::lineCount(err) == 1);
  CHECK(test::readText(dir + "/syntax/catalyst.log").find("Traceback") != std::string::npos);

  // A channel the run does not have: the script's line, and what there is.
  const std::string channel =
      script(dir, "channel.py", "fields = TrivialProducer(registrationName='fields')\n"
                                "v = TrivialProducer(registrationName='velocity')\n");
  CHECK(test::runClogsim(kRun + "--catalyst " + channel + " -o " + dir + "/channel", nullptr, &err) == 2);
  CHECK_THAT(err, StartsWith("clogsim: error: catalyst script '" + channel + "', line 4: LookupError: no Catalyst "
                             "channel named 'velocity': this run has 'fields', 'colloids', 'deposits' (at step 50)"));
  CHECK(test::lineCount(err) == 1);

  // A view with no X server: what to do instead of ParaView's abort.
  const std::string view = script(dir, "view.py", "fields = TrivialProducer(registrationName='fields')\n"
                                                  "v = CreateView('RenderView')\n");
  CHECK(test::runClogsim(kRun + "--catalyst " + view + " -o " + dir + "/view", nullptr, &err) == 2);
  CHECK_THAT(err, StartsWith("clogsim: error: catalyst script '" + view + "', line 4: RuntimeError: rendering in "
                             "situ needs an X server"));
  CHECK_THAT(err, Contains("xvfb-run"));
  CHECK(test::lineCount(err) == 1);
}

TEST_CASE("catalyst: a script failing half-way leaves a run folder that continues", "[catalyst][cli]") {
  ::unsetenv("DISPLAY");
  const std::string dir = test::tempDir("catalyst-late");
  const std::string late = script(dir, "late.py",
                                  "fields = TrivialProducer(registrationName='fields')\n"
                                  "def catalyst_execute(info):\n"
                                  "    if info.timestep >= 100:\n"
                                  "        raise ValueError('no more at step %d' % info.timestep)\n");
  const std::string run = dir + "/run";
  std::string err;
  CHECK(test::runClogsim(kRun + "--catalyst " + late + " -o " + run, nullptr, &err) == 2);
  CHECK_THAT(err, StartsWith("clogsim: error: catalyst script '" + late +
                             "', line 6: ValueError: no more at step 100 (at step 100)"));
  CHECK(test::lineCount(err) == 1);
  // Written up to the failing step: rows, series entries and the checkpoint before it.
  const std::string series = test::readText(run + "/timeseries.csv");
  CHECK(series.find("\n100,") != std::string::npos);
  CHECK(series.find("\n150,") == std::string::npos);
  const std::string pvd = test::readText(run + "/fields.pvd");
  CHECK(pvd.find("fields_000000000100.vti") != std::string::npos);
  CHECK(fs::exists(run + "/checkpoints/checkpoint_000000000050.h5"));
  // ... and continues from it without the script.
  CHECK(test::runClogsim("run -q --restart " + run, nullptr, &err) == 0);
  INFO(err);
  CHECK(test::readText(run + "/timeseries.csv").find("\n200,") != std::string::npos);
  CHECK(fs::exists(run + "/summary.txt"));
}

TEST_CASE("catalyst: live.py offers the running capillary to a viewer that connects (pvpython as the GUI)",
          "[catalyst][live]") {
  ::unsetenv("DISPLAY");
  const std::string dir = test::tempDir("catalyst-live");
  const std::string port = std::to_string(23000 + ::getpid() % 20000);
  // The viewer listens first, as the GUI after Catalyst > Connect; its exit code lands in check.rc.
  const std::string checker = "(pvpython " CLOGSIM_SOURCE_DIR "/pipelines/catalyst/live_check.py --port " + port +
                              " --timeout 90 >" + dir + "/check.out 2>&1; echo $? >" + dir + "/check.rc) &";
  REQUIRE(std::system(checker.c_str()) == 0);
  auto waitFor = [&](const std::string& file, const std::string& text) {
    for (int i = 0; i < 1200; ++i) {  // 120 s
      if (test::readText(file).find(text) != std::string::npos) return true;
      ::usleep(100000);
    }
    return false;
  };
  REQUIRE(waitFor(dir + "/check.out", "listening on port"));
  std::string err;
  ::setenv("CLOGSIM_LIVE_URL", ("localhost:" + port).c_str(), 1);
  const int rc = test::runClogsim("run -q --set box.lx=10 --set box.ly=40 --set colloids.count=4 "
                                  "--set colloids.insert_gap=0.05 --set solvent.body_force=0.001 "
                                  "--set run.steps=4000 --set output.catalyst_interval=50 --catalyst " CLOGSIM_SOURCE_DIR
                                  "/pipelines/catalyst/live.py -o " + dir + "/run",
                                  nullptr, &err);
  ::unsetenv("CLOGSIM_LIVE_URL");
  INFO(err);
  CHECK(rc == 0);
  REQUIRE(waitFor(dir + "/check.rc", "\n"));
  const std::string out = test::readText(dir + "/check.out");
  INFO(out);
  CHECK(test::readText(dir + "/check.rc") == "0\n");
  CHECK_THAT(out, Contains("fields: 10 x 40 cells with velocity, speed"));
  CHECK_THAT(out, Contains("colloids: 4 points with radius"));
  CHECK_THAT(out, Contains("deposits: 10 x 40 cells with occupancy"));
  CHECK_THAT(out, Contains("followed the run to step"));
}
