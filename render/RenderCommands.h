#pragma once
// The rendering subcommands of clogsim, kept here so src/app/main.cpp only
// registers them and clogsim_core stays free of VTK:
//   clogsim plot profile RUN_DIR [-o profile.png]
//   clogsim plot series RUN_DIR|FILE.csv --y COL [--y COL ...] [--x time] [--overlay FILE --overlay-y COL]
//   clogsim movie DIR [-o movie.mp4] [--fps 10] [--ffmpeg PATH]
//   clogsim bench render [--frames 20]
//   clogsim render RUN_DIR --view flow|microscope|deposits|montage|perspective [-o OUT] [--step N | --all]
//                  [--slice-z K] [--focus-z Z]
//   clogsim compare-image --image MICROGRAPH RUN_DIR [--time-h H | --step N] [-o OUT.png]
#include <memory>

namespace CLI {
class App;
}

namespace clogsim::render {

struct RunInfo;

class RenderCommands {
 public:
  /// Adds `plot`, `movie`, `render` and `compare-image` to `app` and `render` to `bench`.
  RenderCommands(CLI::App& app, CLI::App& bench);
  ~RenderCommands();
  RenderCommands(const RenderCommands&) = delete;
  RenderCommands& operator=(const RenderCommands&) = delete;

  /// Whether the parsed command line chose one of them.
  bool chosen() const;
  /// Runs the chosen one; returns the exit code, throws on errors (IoError, ...).
  int run();

 private:
  struct Options;
  static int renderRun(Options& o);
  static int renderFrames(Options& o, const RunInfo& info);
  static int renderBeside(const Options& o, const RunInfo& info);
  static int compareImageRun(Options& o);
  std::unique_ptr<Options> o_;
};

}  // namespace clogsim::render
