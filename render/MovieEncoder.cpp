#include "MovieEncoder.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ImageIO.h"
#include "core/Files.h"
#include "core/StopSignal.h"

extern char** environ;

namespace clogsim::render {
namespace fs = std::filesystem;
namespace {

// "frame2.png" < "frame10.png": runs of digits compare as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i1 = i, j1 = j;
      while (i1 < a.size() && std::isdigit(static_cast<unsigned char>(a[i1]))) ++i1;
      while (j1 < b.size() && std::isdigit(static_cast<unsigned char>(b[j1]))) ++j1;
      std::string na = a.substr(i, i1 - i), nb = b.substr(j, j1 - j);
      na.erase(0, std::min(na.find_first_not_of('0'), na.size()));
      nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size()));
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = i1;
      j = j1;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::string> pngsIn(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" && entry.is_regular_file()) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    return naturalLess(fs::path(a).filename().string(), fs::path(b).filename().string());
  });
  return files;
}

// Progress on stderr: rewritten in place on a terminal, every 10 % otherwise.
class Progress {
 public:
  Progress(bool on, int total) : on_(on), total_(total), tty_(::isatty(STDERR_FILENO)) {}
  void frame(int done) {
    if (!on_) return;
    if (tty_) {
      std::fprintf(stderr, "\rmovie: frame %d / %d", done, total_);
      if (done == total_) std::fprintf(stderr, "\n");
    } else if (done == total_ || (done * 10) / total_ != ((done - 1) * 10) / total_) {
      std::fprintf(stderr, "movie: frame %d / %d\n", done, total_);
    }
  }

 private:
  bool on_;
  int total_;
  bool tty_;
};

struct Frame {
  vtkSmartPointer<vtkImageData> image;
  int width = 0, height = 0;
};

Frame loadFrame(const std::string& path, int index, const Frame* first) {
  Frame f;
  f.image = readPng(path);  // throws IoError naming the file
  int dims[3];
  f.image->GetDimensions(dims);
  f.width = dims[0];
  f.height = dims[1];
  if (first && (f.width != first->width || f.height != first->height)) {
    throw IoError("frame " + std::to_string(index + 1) + " '" + path + "' is " + std::to_string(f.width) + "x" +
                  std::to_string(f.height) + ", the first frame is " + std::to_string(first->width) + "x" +
                  std::to_string(first->height));
  }
  return f;
}

std::string lastLines(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last.empty() ? "no message" : last;
}

// The files an encoder writes before the movie is complete (the .partial
// movie, ffmpeg's log): removed however the encoding ends, unless kept.
class PartialFiles {
 public:
  explicit PartialFiles(std::vector<std::string> paths) : paths_(std::move(paths)) {}
  ~PartialFiles() {
    std::error_code ec;
    for (const std::string& p : paths_) fs::remove(p, ec);
  }
  PartialFiles(const PartialFiles&) = delete;
  PartialFiles& operator=(const PartialFiles&) = delete;

 private:
  std::vector<std::string> paths_;
};

// SIGPIPE ignored while it lives: a dying ffmpeg gives EPIPE to report, not death.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGPIPE, &ignore, &previous_);
  }
  ~IgnoreSigpipe() { ::sigaction(SIGPIPE, &previous_, nullptr); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  struct sigaction previous_ {};
};

// ffmpeg as a child reading raw frames on its standard input. A child still
// running when this is destroyed (an error, SIGINT or SIGTERM) is killed and
// reaped. Waiting for it, and writing to it, ask StopSignal::checkStop.
class FfmpegChild {
 public:
  FfmpegChild(std::vector<std::string> args, const std::string& log) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe(fds) != 0) throw IoError(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int spawned = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (spawned != 0) {
      ::close(fds[1]);
      pid_ = -1;
      throw IoError("cannot start '" + args[0] + "': " + std::strerror(spawned));
    }
    fd_ = fds[1];
    ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);  // so that a full pipe cannot block a stop
  }
  ~FfmpegChild() {
    closeInput();
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
  FfmpegChild(const FfmpegChild&) = delete;
  FfmpegChild& operator=(const FfmpegChild&) = delete;

  /// Writes all of `data`; false when ffmpeg stopped reading.
  bool write(const std::vector<unsigned char>& data) {
    std::size_t written = 0;
    while (written < data.size()) {
      StopSignal::checkStop("encoding the movie");
      const ssize_t n = ::write(fd_, data.data() + written, data.size() - written);
      if (n > 0) {
        written += static_cast<std::size_t>(n);
      } else if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
        pollfd p{fd_, POLLOUT, 0};
        ::poll(&p, 1, 100);  // a signal or 0.1 s: then checkStop again
      } else {
        return false;
      }
    }
    return true;
  }

  /// Closes its input and waits for it to finish; true when it exited with 0.
  bool finish() {
    closeInput();
    int status = 0;
    for (;;) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) break;
      if (r < 0 && errno != EINTR) throw IoError(std::string("waiting for ffmpeg: ") + std::strerror(errno));
      StopSignal::checkStop("encoding the movie");
      ::poll(nullptr, 0, 20);
    }
    pid_ = -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }

 private:
  void closeInput() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  pid_t pid_ = -1;
  int fd_ = -1;
};

std::vector<std::string> ffmpegArgs(const std::string& ffmpeg, const Frame& first, double frameRate,
                                    const std::string& partial) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", frameRate);
  const std::string size = std::to_string(first.width) + "x" + std::to_string(first.height);
  return {ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
          "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-framerate", rate, "-i", "pipe:0",
          // Players (and yuv420p itself) need even dimensions: odd ones lose one pixel.
          "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
          "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-r", rate, "-f", "mp4", partial};
}

// VTK images are stored bottom row first; video is top row first.
void topRowFirst(const Frame& f, std::vector<unsigned char>& rows) {
  const std::size_t stride = static_cast<std::size_t>(f.width) * 3;
  rows.resize(stride * f.height);
  const auto* src = static_cast<const unsigned char*>(f.image->GetScalarPointer());
  for (int y = 0; y < f.height; ++y) std::memcpy(rows.data() + stride * (f.height - 1 - y), src + stride * y, stride);
}

// Runs ffmpeg with the raw RGB frames on its standard input. A bad frame, a
// failing ffmpeg or a stop signal kill ffmpeg; the caller removes `partial`.
void encodeWithFfmpeg(const std::string& ffmpeg, const std::vector<std::string>& frames,
                      const std::string& partial, const MovieOptions& options, MovieResult& result) {
  const Frame first = loadFrame(frames[0], 0, nullptr);
  result.width = first.width / 2 * 2;
  result.height = first.height / 2 * 2;
  const std::string log = partial + ".log";
  const PartialFiles logFile({log});
  const IgnoreSigpipe ignoreSigpipe;
  FfmpegChild child(ffmpegArgs(ffmpeg, first, options.frameRate, partial), log);
  Progress progress(options.progress, static_cast<int>(frames.size()));
  std::vector<unsigned char> rows;
  bool reading = true;
  for (std::size_t i = 0; i < frames.size() && reading; ++i) {
    StopSignal::checkStop("encoding the movie");
    topRowFirst(i == 0 ? first : loadFrame(frames[i], static_cast<int>(i), &first), rows);
    reading = child.write(rows);
    if (reading) progress.frame(static_cast<int>(i + 1));
  }
  if (!child.finish() || !reading) throw IoError("ffmpeg failed (" + lastLines(log) + ")");
  result.encoder = "ffmpeg libx264";
  result.frames = static_cast<int>(frames.size());
}

void encodeWithTheora(const std::vector<std::string>& frames, const std::string& partial,
                      const MovieOptions& options, MovieResult& result) {
  const Frame first = loadFrame(frames[0], 0, nullptr);
  result.width = first.width / 2 * 2;
  result.height = first.height / 2 * 2;
  auto current = vtkSmartPointer<vtkImageData>::New();
  current->SetDimensions(result.width, result.height, 1);
  current->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkOggTheoraWriter> writer;
  writer->SetInputData(current);
  writer->SetFileName(partial.c_str());
  writer->SetRate(std::max(1, static_cast<int>(std::lround(options.frameRate))));
  writer->SetQuality(2);  // the best of 0..2
  writer->SubsamplingOn();  // 4:2:0, as the H.264 files
  writer->Start();
  Progress progress(options.progress, static_cast<int>(frames.size()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    StopSignal::checkStop("encoding the movie");
    const Frame f = i == 0 ? first : loadFrame(frames[i], static_cast<int>(i), &first);
    // Keep the even part (the top row and right column go for odd sizes).
    const std::size_t from = static_cast<std::size_t>(f.width) * 3, to = static_cast<std::size_t>(result.width) * 3;
    const auto* src = static_cast<const unsigned char*>(f.image->GetScalarPointer());
    auto* dst = static_cast<unsigned char*>(current->GetScalarPointer());
    for (int y = 0; y < result.height; ++y) std::memcpy(dst + to * y, src + from * y, to);
    current->Modified();
    writer->Write();
    if (writer->GetError()) throw IoError("vtkOggTheoraWriter could not write '" + partial + "'");
    progress.frame(static_cast<int>(i + 1));
  }
  writer->End();
  result.encoder = "vtkOggTheoraWriter";
  result.frames = static_cast<int>(frames.size());
}

}  // namespace

std::vector<std::string> MovieEncoder::listFrames(const std::string& dir) {
  if (!fs::is_directory(dir)) throw IoError("'" + dir + "' is not a folder of frames or a run folder");
  std::vector<std::string> frames = pngsIn(dir);
  if (frames.empty()) frames = pngsIn(fs::path(dir) / "frames");
  if (frames.empty()) throw IoError("no PNG frames in '" + dir + "' or '" + (fs::path(dir) / "frames").string() + "'");
  return frames;
}

std::string MovieEncoder::requestedFfmpeg(const MovieOptions& options) {
  if (!options.ffmpeg.empty()) return options.ffmpeg;
  const char* env = std::getenv("CLOGSIM_FFMPEG");
  return env ? env : "";
}

std::string MovieEncoder::findFfmpeg(const MovieOptions& options) {
  const std::string requested = requestedFfmpeg(options);
  const std::string name = requested.empty() ? "ffmpeg" : requested;
  auto executable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) return executable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const fs::path candidate = fs::path(d.empty() ? "." : d) / name;
    if (executable(candidate)) return candidate.string();
  }
  return "";
}

MovieResult MovieEncoder::encode(const std::vector<std::string>& frames, const std::string& output,
                                 const MovieOptions& options) {
  if (!(options.frameRate > 0.0)) throw std::invalid_argument("the frame rate must be > 0");
  if (frames.empty()) throw IoError("no frames to encode");
  MovieResult result;
  const std::string ffmpeg = findFfmpeg(options), requested = requestedFfmpeg(options);
  if (ffmpeg.empty() && !requested.empty()) {
    const std::string by = options.ffmpeg.empty() ? "CLOGSIM_FFMPEG" : "--ffmpeg";
    throw ConfigError(by + " '" + requested + "' is not an executable file" +
                      (requested.find('/') == std::string::npos ? " on PATH" : "") + " (without " + by +
                      ", a missing ffmpeg means an Ogg Theora movie written by VTK)");
  }
  fs::path target = output;
  if (ffmpeg.empty()) target.replace_extension(".ogv");
  if (target.has_parent_path()) prepareOutputDirectory(target.parent_path().string());
  const std::string partial = target.string() + ".partial";
  const PartialFiles partialMovie({partial});  // gone once renamed; removed on any error or stop
  if (ffmpeg.empty()) encodeWithTheora(frames, partial, options, result);
  else encodeWithFfmpeg(ffmpeg, frames, partial, options, result);
  std::error_code ec;
  fs::rename(partial, target, ec);
  if (ec) throw IoError("cannot rename '" + partial + "' to '" + target.string() + "': " + ec.message());
  result.path = target.string();
  // Said once the movie is there, so that a failure is still the one line of its error.
  if (ffmpeg.empty())
    std::fprintf(stderr, "clogsim: ffmpeg not found; wrote Ogg Theora with VTK instead: %s\n", result.path.c_str());
  return result;
}

}  // namespace clogsim::render
