#include "catalyst/CatalystHook.h"

#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "catalyst/CatalystRun.h"
#include "core/Errors.h"
#include "core/Files.h"

#ifndef CLOGSIM_CATALYST_MODULE
#error "CLOGSIM_CATALYST_MODULE (the module's file name) comes from src/catalyst/CMakeLists.txt"
#endif

namespace clogsim::catalyst {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string channelNote(const Channels& c) {
  std::string names;
  for (const std::string& n : c.names()) names += (names.empty() ? "'" : ", '") + n + "'";
  std::string note = "this run has " + names;
  if (!c.has(kColloids)) note += " ('colloids' and 'deposits' only in runs with colloids)";
  return note;
}

// The module next to the program (the build tree and an install keep them
// together), unless CLOGSIM_CATALYST_MODULE names another file.
std::string modulePath() {
  if (const char* env = std::getenv("CLOGSIM_CATALYST_MODULE"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ((ec ? fs::path(".") : exe.parent_path()) / CLOGSIM_CATALYST_MODULE).string();
}

// ParaView's Catalyst starts MPI (its VTK is built with it). clogsim runs as
// one process, and OpenMPI's singleton start without its daemon and with only
// the in-process transport takes a third of the time (0.3 s instead of 1 s
// here). Left alone under mpirun and when the user set either option.
void quickSingletonMpi() {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK")) return;
  ::setenv("OMPI_MCA_ess_singleton_isolated", "1", /*overwrite=*/0);
  ::setenv("OMPI_MCA_btl", "self", 0);
}

// Bytes of the files under <dir>/catalyst/.
std::uint64_t catalystBytes(const std::string& dir) {
  std::uint64_t bytes = 0;
  std::error_code ec;
  const fs::path root = fs::path(dir) / "catalyst";
  if (!fs::is_directory(root, ec)) return 0;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec)) bytes += it->file_size(ec);
  return bytes;
}

}  // namespace

std::unique_ptr<Backend> loadBackend() {
  using Entry = Backend* (*)(int);
  static Entry entry = nullptr;
  if (!entry) {
    quickSingletonMpi();
    const std::string path = modulePath();
    // RTLD_GLOBAL: Python's own extension modules, loaded later by ParaView's
    // interpreter, expect libpython's symbols in the global scope. RTLD_LAZY:
    // binding every function of ParaView's 300 libraries up front took seconds.
    void* module = ::dlopen(path.c_str(), RTLD_LAZY | RTLD_GLOBAL);
    if (!module) {
      const char* why = ::dlerror();
      throw ConfigError("--catalyst: cannot load clogsim's ParaView Catalyst module '" + path +
                        "': " + (why ? why : "unknown reason") +
                        " (it is built next to clogsim; CLOGSIM_CATALYST_MODULE may name it)");
    }
    entry = reinterpret_cast<Entry>(::dlsym(module, "clogsim_catalyst_backend"));
    if (!entry) throw ConfigError("--catalyst: '" + path + "' is not clogsim's Catalyst module");
  }
  std::unique_ptr<Backend> backend(entry(kBackendAbi));
  if (!backend) throw ConfigError("--catalyst: the Catalyst module is from another clogsim build; rebuild it");
  return backend;
}

CatalystHook::CatalystHook(const Config& config, const std::vector<std::string>& scripts)
    : interval_(config.output.catalystInterval), channels_(config) {
  for (const std::string& s : scripts) scripts_.push_back({s, fs::absolute(s).lexically_normal().string()});
}

CatalystHook::~CatalystHook() {
  if (!backend_) return;
  std::ostringstream os;
  os << "# clogsim: " << calls_ << " Catalyst calls; start " << startSeconds_ << " s; field samples "
     << channels_.sampleSeconds() << " s; channels computed in " << channels_.buildSeconds() << " s\n";
  backend_->finish(os.str());
}

void CatalystHook::begin(const State& s, const std::string& dir, bool restarted) {
  const auto t0 = Clock::now();
  dir_ = dir;
  bytesBefore_ = catalystBytes(dir);
  BackendStart st;
  st.runDir = dir;
  st.logPath = (fs::path(dir) / "catalyst.log").string();
  st.scripts = scripts_;
  st.channels = channels_.names();
  st.channelNote = channelNote(channels_);
  {
    std::ostringstream os;
    os << "# " << versionString() << ": Catalyst " << (restarted ? "continuing" : "starting") << " at step "
       << s.step << ", every " << interval_ << " steps; channels";
    for (const std::string& n : channels_.names()) os << " " << n;
    os << "\n";
    std::ofstream(st.logPath, std::ios::app) << os.str();
  }
  // Loaded here rather than at the check, so that the run's cost of Catalyst includes it.
  backend_ = loadBackend();
  const std::string error = backend_->start(st);
  startSeconds_ = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!error.empty()) throw ConfigError(error);
  runStart_ = Clock::now();
}

void CatalystHook::afterStep(const State& s) {
  const auto t0 = Clock::now();
  channels_.afterStep(s);
  if (static_cast<std::int64_t>(s.step) % interval_ == 0) {
    ++calls_;
    channels_.beginCall(s);
    const std::string error = backend_->call(s.time(), s.step, channels_);
    channels_.endCall();
    if (!error.empty()) throw ConfigError(error);
  }
  stepSeconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

void CatalystHook::finish(const State& /*s*/) {
  runSeconds_ = std::chrono::duration<double>(Clock::now() - runStart_).count();
}

void CatalystHook::summarize(std::ostream& out) const {
  const double total = startSeconds_ + stepSeconds_;
  out << "catalyst: " << calls_ << " calls (every " << interval_ << " steps) of " << scripts_.size()
      << (scripts_.size() == 1 ? " script" : " scripts") << "; start-up " << startSeconds_ << " s, in the steps "
      << stepSeconds_ << " s (" << 1e3 * stepSeconds_ / static_cast<double>(std::max<std::int64_t>(calls_, 1))
      << " ms per call); " << total << " s = " << 100.0 * total / std::max(runSeconds_ + startSeconds_, 1e-9)
      << " % of the wall time with the start-up (catalyst.log splits it)\n";
}

std::uint64_t CatalystHook::bytesWritten() const {
  const std::uint64_t now = catalystBytes(dir_);
  return now > bytesBefore_ ? now - bytesBefore_ : 0;
}

// ---- CatalystRun.h ----

bool available() { return true; }

void checkScripts(const std::vector<std::string>& scripts) {
  for (const std::string& s : scripts) {
    std::error_code ec;
    const fs::path p(s);
    if (!fs::exists(p, ec)) throw ConfigError("--catalyst: no such script '" + s + "'");
    // paraview.catalyst also takes a package: a folder with __init__.py, or a .zip of one.
    if (fs::is_directory(p, ec)) {
      if (!fs::exists(p / "__init__.py", ec))
        throw ConfigError("--catalyst: '" + s + "' is a folder without __init__.py, not a Catalyst script");
      continue;
    }
    if (!std::ifstream(s)) throw ConfigError("--catalyst: cannot read script '" + s + "'");
  }
  // A missing module is said now, before anything is written; it is loaded when the run starts.
  if (!scripts.empty() && !fs::exists(modulePath()))
    throw ConfigError("--catalyst: clogsim's ParaView Catalyst module '" + modulePath() +
                      "' is missing (it is built next to clogsim; CLOGSIM_CATALYST_MODULE may name it)");
}

std::unique_ptr<OutputHook> makeHook(const Config& config, const std::vector<std::string>& scripts) {
  return std::make_unique<CatalystHook>(config, scripts);
}

}  // namespace clogsim::catalyst
