#pragma once
// The record of a run's input in its folder: config.toml, every key of the
// resolved config (io/ConfigFile.h) under a header naming the program and
// its revision. Such a file runs again as it is (clogsim run -c config.toml).
// Written when the run begins, after every check (restart included) has
// passed, so a refused run leaves the folder as it was; a continuation
// rewrites it with the keys the restart changed.
#include "sim/OutputHook.h"

namespace clogsim {

class RunRecord : public OutputHook {
 public:
  std::string name() const override { return "config"; }
  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State&) override {}
};

}  // namespace clogsim
