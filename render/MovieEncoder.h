#pragma once
// Movies from a folder of PNG frames.
//
// With ffmpeg: H.264 in MP4 that plays everywhere (libx264, yuv420p, even
// width and height through a scale filter, the index at the front with
// +faststart). The frames are decoded here, checked (readable, one size)
// and piped to ffmpeg as raw RGB, so a bad frame is reported by name before
// anything is encoded and ffmpeg never guesses file-name patterns.
// Without ffmpeg on PATH, VTK's vtkOggTheoraWriter writes an Ogg Theora .ogv
// instead, and says so. An ffmpeg named by --ffmpeg or CLOGSIM_FFMPEG that is
// not an executable file is a ConfigError, never a silent fallback.
//
// The output appears atomically: it is written under a temporary name
// (<output>.partial, ffmpeg's messages in <output>.partial.log) and renamed
// once complete. A bad frame, a failing ffmpeg or SIGINT / SIGTERM
// (StopSignal::checkStop, asked for every frame and while waiting for
// ffmpeg: Interrupted) kill ffmpeg and remove both temporary files.
#include <string>
#include <vector>

namespace clogsim::render {

struct MovieOptions {
  double frameRate = 10.0;  ///< frames per second of the movie
  /// The ffmpeg program: a name looked up on PATH or a path. Default: the
  /// environment's CLOGSIM_FFMPEG, else "ffmpeg".
  std::string ffmpeg;
  bool progress = true;  ///< "movie: frame i / n" on stderr
};

struct MovieResult {
  std::string path;     ///< the file written (.ogv when Theora was the fallback)
  std::string encoder;  ///< "ffmpeg libx264" or "vtkOggTheoraWriter"
  int frames = 0;
  int width = 0, height = 0;  ///< of the movie (even)
};

class MovieEncoder {
 public:
  /// The frames of `dir`: its *.png files or, if it has none, those of
  /// dir/frames (a run folder), in natural order (frame2 before frame10).
  /// Throws IoError when there are none.
  static std::vector<std::string> listFrames(const std::string& dir);

  /// What --ffmpeg (options.ffmpeg) or else CLOGSIM_FFMPEG names; "" when neither does.
  static std::string requestedFfmpeg(const MovieOptions& options);

  /// The ffmpeg executable `options` points at (the requested one, else
  /// "ffmpeg" on PATH), or "" when it is not an executable file.
  static std::string findFfmpeg(const MovieOptions& options);

  /// Encodes `frames` into `output`. Throws IoError for an unreadable frame, a
  /// frame of another size or a failed encoder; ConfigError for a requested
  /// ffmpeg that is missing; Interrupted on SIGINT / SIGTERM;
  /// std::invalid_argument for a frame rate <= 0.
  static MovieResult encode(const std::vector<std::string>& frames, const std::string& output,
                            const MovieOptions& options);
};

}  // namespace clogsim::render
