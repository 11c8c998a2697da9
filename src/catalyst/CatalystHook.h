#pragma once
// The output hook that runs Catalyst scripts (CatalystRun.h) in the run loop:
// clogsim's side of the seam of CatalystBackend.h. It samples the fields,
// computes the channels a script asks for (Channels) and hands them to the
// ParaView module, which it loads when the run starts; nothing here links
// ParaView.
//
// Everything ParaView and the scripts report goes to <run>/catalyst.log; a
// failing script stops the run with one line naming the script and the line
// (a ConfigError), after which the folder holds what was written up to then
// (checkpoints, series, extracts), as after any stop.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "catalyst/CatalystBackend.h"
#include "catalyst/CatalystChannels.h"
#include "sim/OutputHook.h"

namespace clogsim::catalyst {

class CatalystHook : public OutputHook {
 public:
  /// `scripts` as given on the command line (checked by checkScripts).
  CatalystHook(const Config& config, const std::vector<std::string>& scripts);
  ~CatalystHook() override;

  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  void finish(const State& s) override;
  /// The cost line of summary.txt: start-up, calls, share of the wall time.
  void summarize(std::ostream& out) const override;
  void save(NamedArrays& out) const override { channels_.save(out); }
  void restore(const NamedArrays& in) override { channels_.restore(in); }
  /// Growth in this run of the files under <run>/catalyst/, where the
  /// scripts of pipelines/catalyst/ put their extracts.
  std::uint64_t bytesWritten() const override;
  std::string name() const override { return "catalyst"; }

 private:
  std::int64_t interval_;
  std::string dir_;
  std::uint64_t bytesBefore_ = 0;  ///< under <run>/catalyst/ when the run (or its continuation) began
  std::vector<ScriptName> scripts_;
  Channels channels_;
  std::unique_ptr<Backend> backend_;
  double startSeconds_ = 0.0;  ///< loading the module, starting ParaView, loading the scripts
  double stepSeconds_ = 0.0;   ///< in afterStep: field samples, channels, the scripts
  double runSeconds_ = 0.0;    ///< from the end of begin() to finish()
  std::chrono::steady_clock::time_point runStart_;
  std::int64_t calls_ = 0;
};

/// Loads the ParaView module (once) and returns a new backend; throws
/// ConfigError saying why it cannot.
std::unique_ptr<Backend> loadBackend();

}  // namespace clogsim::catalyst
