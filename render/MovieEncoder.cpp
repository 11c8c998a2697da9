#include "MovieEncoder.h"

#include <fcntl.h>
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

// Runs ffmpeg with the raw RGB frames on its standard input.
void encodeWithFfmpeg(const std::string& ffmpeg, const std::vector<std::string>& frames,
                      const std::string& partial, const MovieOptions& options, MovieResult& result) {
  const Frame first = loadFrame(frames[0], 0, nullptr);
  result.width = first.width / 2 * 2;
  result.height = first.height / 2 * 2;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", options.frameRate);
  const std::string size = std::to_string(first.width) + "x" + std::to_string(first.height);
  std::vector<std::string> args = {
      ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-framerate", rate, "-i", "pipe:0",
      // Players (and yuv420p itself) need even dimensions: odd ones lose one pixel.
      "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2",
      "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-r", rate, "-f", "mp4", partial};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int pipeFds[2];
  if (::pipe(pipeFds) != 0) throw IoError(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  const std::string log = partial + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipeFds[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipeFds[0]);
  if (spawned != 0) {
    ::close(pipeFds[1]);
    throw IoError("cannot start '" + ffmpeg + "': " + std::strerror(spawned));
  }

  // A dying ffmpeg must give us EPIPE to report, not kill us with SIGPIPE.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  Progress progress(options.progress, static_cast<int>(frames.size()));
  std::string failure;
  std::vector<unsigned char> rows;
  for (std::size_t i = 0; i < frames.size() && failure.empty(); ++i) {
    Frame f;
    try {
      f = i == 0 ? first : loadFrame(frames[i], static_cast<int>(i), &first);
    } catch (const IoError& e) {
      failure = e.what();
      break;
    }
    // VTK images are stored bottom row first; video is top row first.
    const std::size_t stride = static_cast<std::size_t>(f.width) * 3;
    rows.resize(stride * f.height);
    const auto* src = static_cast<const unsigned char*>(f.image->GetScalarPointer());
    for (int y = 0; y < f.height; ++y)
      std::memcpy(rows.data() + stride * (f.height - 1 - y), src + stride * y, stride);
    std::size_t written = 0;
    while (written < rows.size()) {
      const ssize_t n = ::write(pipeFds[1], rows.data() + written, rows.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        failure = "ffmpeg stopped reading frames";
        break;
      }
      written += static_cast<std::size_t>(n);
    }
    if (failure.empty()) progress.frame(static_cast<int>(i + 1));
  }
  ::close(pipeFds[1]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string message = lastLines(log);
  std::error_code ec;
  fs::remove(log, ec);
  if (!failure.empty() || !ok) {
    fs::remove(partial, ec);
    if (!failure.empty() && failure != "ffmpeg stopped reading frames") throw IoError(failure);
    throw IoError("ffmpeg failed (" + message + ")");
  }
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

std::string MovieEncoder::findFfmpeg(const MovieOptions& options) {
  std::string name = options.ffmpeg;
  if (name.empty()) {
    const char* env = std::getenv("CLOGSIM_FFMPEG");
    name = env && *env ? env : "ffmpeg";
  }
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const fs::path candidate = fs::path(d.empty() ? "." : d) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

MovieResult MovieEncoder::encode(const std::vector<std::string>& frames, const std::string& output,
                                 const MovieOptions& options) {
  if (!(options.frameRate > 0.0)) throw std::invalid_argument("the frame rate must be > 0");
  if (frames.empty()) throw IoError("no frames to encode");
  MovieResult result;
  const std::string ffmpeg = findFfmpeg(options);
  fs::path target = output;
  if (ffmpeg.empty()) {
    target.replace_extension(".ogv");
    std::fprintf(stderr, "clogsim: ffmpeg not found; writing Ogg Theora with VTK instead: %s\n",
                 target.string().c_str());
  }
  if (target.has_parent_path()) prepareOutputDirectory(target.parent_path().string());
  const std::string partial = target.string() + ".partial";
  if (ffmpeg.empty()) {
    try {
      encodeWithTheora(frames, partial, options, result);
    } catch (...) {
      std::error_code ec;
      fs::remove(partial, ec);
      throw;
    }
  } else {
    encodeWithFfmpeg(ffmpeg, frames, partial, options, result);
  }
  std::error_code ec;
  fs::rename(partial, target, ec);
  if (ec) throw IoError("cannot rename '" + partial + "' to '" + target.string() + "': " + ec.message());
  result.path = target.string();
  return result;
}

}  // namespace clogsim::render
