// clogsim keys: every config key with its unit, range, meaning and default,
// from the key registry (io/ConfigKeys.h); --markdown for the README's table.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/Command.h"
#include "io/ConfigKeys.h"

namespace clogsim {
namespace {

class KeysCommand : public Command {
 public:
  explicit KeysCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("keys", "list every config key with its unit, range and default");
    cmd_->add_flag("--markdown", markdown_, "print the keys as a Markdown table (the README's)");
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override {
    if (markdown_) {
      std::fputs(config::keysMarkdown().c_str(), stdout);
      return 0;
    }
    for (const std::string& line : config::describeKeys()) std::printf("%s\n", line.c_str());
    return 0;
  }

 private:
  CLI::App* cmd_;
  bool markdown_ = false;
};

}  // namespace

std::unique_ptr<Command> makeKeysCommand(CLI::App& app) { return std::make_unique<KeysCommand>(app); }

}  // namespace clogsim
