#include <CLI/CLI.hpp>

#include "app/Command.h"

namespace clogsim {

Commands registerCommands(CLI::App& app) {
  Commands all;
  all.push_back(makeRunCommand(app));
  all.push_back(makeKeysCommand(app));
  all.push_back(makeInspectCommand(app));
  CLI::App* bench = app.add_subcommand("bench", "benchmarks that print speed and memory figures");
  bench->require_subcommand(1);
  all.push_back(makeBenchCommand(app, *bench));
  CLI::App* measure = app.add_subcommand("measure", "measurements that print a table");
  measure->require_subcommand(1);
  all.push_back(makeMeasureCommand(*measure));
  all.push_back(makeUnitsCommand(app));
  all.push_back(makeCompareCommand(app));
  all.push_back(makeCalibrateCommand(app));
  all.push_back(makeStudyCommand(app));
  all.push_back(makeDarcyCommand(app));
#ifdef CLOGSIM_HAVE_RENDER
  all.push_back(makeRenderCommands(app, *bench));
  all.push_back(makeReportCommand(app));
#endif
  return all;
}

}  // namespace clogsim
