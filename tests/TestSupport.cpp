#include "TestSupport.h"

#include <omp.h>

#include "sim/Simulation.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace clogsim::test {
namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

State stateAfter(const Config& config, std::int64_t steps, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  Simulation sim(config);
  sim.advance(steps);
  omp_set_num_threads(before);
  return sim.state();
}

std::string tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("clogsim-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

int runClogsim(const std::string& args, std::string* out, std::string* err, const std::string& prefix) {
  const std::string d = tempDir("cli-capture");
  const std::string cmd = (prefix.empty() ? "" : prefix + " ") + std::string(CLOGSIM_BINARY) + " " + args + " >" + d +
                          "/out 2>" + d + "/err </dev/null";
  const int status = std::system(cmd.c_str());
  if (out) *out = readText(d + "/out");
  if (err) *err = readText(d + "/err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace clogsim::test
