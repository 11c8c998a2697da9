#include "TestSupport.h"

#include "io/Checkpoint.h"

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

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = readText(e.path().string());
  return m;
}

std::string dataRows(const fs::path& csv) {
  std::istringstream in(readText(csv.string()));
  std::string line, rows;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') rows += line + "\n";
  return rows;
}

void resealCheckpoint(const std::string& path) {
  const std::string image = readText(path).substr(Checkpoint::kHeaderBytes);
  writeText(path, Checkpoint::header(image) + image);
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
