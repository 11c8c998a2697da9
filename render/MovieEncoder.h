#pragma once
// Movies from a folder of PNG frames.
//
// With ffmpeg: H.264 in MP4 that plays everywhere (libx264, yuv420p, even
// width and height through a scale filter, the index at the front with
// +faststart). The frames are decoded here, checked (readable, one size)
// and piped to ffmpeg as raw RGB, so a bad frame is reported by name before
// anything is encoded and ffmpeg never guesses file-name patterns.
// Without ffmpeg (not on PATH, or the configured path missing): VTK's
// vtkOggTheoraWriter writes an Ogg Theora .ogv instead, and says so.
//
// The output appears atomically: it is written under a temporary name and
// renamed once complete.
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

  /// The ffmpeg executable `options` points at, or "" when it does not exist.
  static std::string findFfmpeg(const MovieOptions& options);

  /// Encodes `frames` into `output`. Throws IoError for an unreadable frame, a
  /// frame of another size or a failed encoder; std::invalid_argument for a
  /// frame rate <= 0.
  static MovieResult encode(const std::vector<std::string>& frames, const std::string& output,
                            const MovieOptions& options);
};

}  // namespace clogsim::render
