// clogsim study FILE: every run of a study file (study/StudyFile.h) in turn,
// one folder each, each as its own `clogsim run` process. Finished runs
// (summary.txt present) are skipped, a stopped run continues from its newest
// checkpoint; SIGINT/SIGTERM are passed on to the run, which checkpoints, and
// the same command later continues the study. Progress and an ETA go to stderr.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "app/Command.h"
#include "core/Errors.h"
#include "io/Checkpoint.h"
#include "core/StopSignal.h"
#include "study/StudyFile.h"
#include "core/Format.h"

extern char** environ;

namespace clogsim {
namespace {
namespace fs = std::filesystem;

// Runs this program with `args`; forwards SIGINT/SIGTERM to it. Returns its exit
// code (128 + signal if it died of one), and the signal the driver received.
int spawnSelf(const std::vector<std::string>& args, int* received) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0)
    throw IoError("cannot start a clogsim run");
  bool forwarded = false;
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    }
    if (const int sig = StopSignal::received(); sig && !forwarded) {
      ::kill(pid, SIGTERM);
      forwarded = true;
      *received = sig;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

int runStudy(const std::string& file, std::string outRoot, bool dryRun) {
  const study::Study s = study::readStudy(file);
  if (outRoot.empty()) outRoot = (fs::path("out") / s.name).string();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::size_t finished = 0, ranNow = 0;
  auto status = [&](const study::StudyRun& r) {
    const fs::path dir = fs::path(outRoot) / r.name;
    if (fs::exists(dir / "summary.txt")) return std::string("finished");
    try {
      Checkpoint::find(dir.string());
      return std::string("stopped");
    } catch (const IoError&) {
      return std::string("new");
    }
  };
  std::fprintf(stderr, "study '%s': %zu runs into %s\n", s.name.c_str(), s.runs.size(), outRoot.c_str());
  if (dryRun) {
    for (const study::StudyRun& r : s.runs) {
      std::string sets;
      for (const std::string& x : r.sets) sets += " --set " + x;
      std::printf("%-12s %-9s%s\n", r.name.c_str(), status(r).c_str(), sets.c_str());
    }
    return 0;
  }
  fs::create_directories(outRoot);
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const study::StudyRun& r = s.runs[i];
    const std::string dir = (fs::path(outRoot) / r.name).string();
    const std::string st = status(r);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    std::string eta;
    if (ranNow > 0) {
      const double left = elapsed / static_cast<double>(ranNow) * static_cast<double>(s.runs.size() - i) / 60.0;
      eta = ", about " + (left >= 10.0 ? std::to_string(std::lround(left)) : significant(left, 2)) + " min left";
    }
    if (st == "finished") {
      ++finished;
      std::fprintf(stderr, "study '%s': run %zu/%zu '%s' finished earlier: skipped\n", s.name.c_str(), i + 1,
                   s.runs.size(), r.name.c_str());
      continue;
    }
    std::vector<std::string> args;
    if (st == "stopped") {
      args = {"run", "--restart", dir, "--progress"};
    } else {
      args = {"run", "--output", dir, "--overwrite", "--progress"};
      for (const std::string& c : s.configs) args.insert(args.end(), {"--config", c});
      for (const std::string& x : s.sets) args.insert(args.end(), {"--set", x});
      for (const std::string& x : r.sets) args.insert(args.end(), {"--set", x});
    }
    std::fprintf(stderr, "study '%s': run %zu/%zu '%s' (%s)%s\n", s.name.c_str(), i + 1, s.runs.size(),
                 r.name.c_str(), st == "stopped" ? "continuing from its checkpoint" : "starting", eta.c_str());
    int received = 0;
    const int rc = spawnSelf(args, &received);
    if (received) {
      std::fprintf(stderr, "study '%s': stopped by signal %d during run '%s'; the same command continues it\n",
                   s.name.c_str(), received, r.name.c_str());
      return 128 + received;
    }
    if (rc != 0) {
      std::fprintf(stderr, "study '%s': run '%s' failed (exit %d); fix it and run the same command again\n",
                   s.name.c_str(), r.name.c_str(), rc);
      return rc;
    }
    ++ranNow;
    ++finished;
  }
  std::fprintf(stderr, "study '%s': all %zu runs finished (%zu now) in %.1f min\n", s.name.c_str(), finished,
               ranNow, std::chrono::duration<double>(Clock::now() - start).count() / 60.0);
  return 0;
}

class StudyCommand : public Command {
 public:
  explicit StudyCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("study", "run every run of a study file in turn; resumes where it stopped");
    cmd_->add_option("file", file_, "study file (pipelines/study/*.toml)")->required();
    cmd_->add_option("-o,--output", output_, "folder of the study's runs (default out/<study name>)");
    cmd_->add_flag("--dry-run", dryRun_, "list the runs and their state without running");
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override { return runStudy(file_, output_, dryRun_); }

 private:
  CLI::App* cmd_;
  std::string file_, output_;
  bool dryRun_ = false;
};

}  // namespace

std::unique_ptr<Command> makeStudyCommand(CLI::App& app) { return std::make_unique<StudyCommand>(app); }

}  // namespace clogsim
