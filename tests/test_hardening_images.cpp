// Damaged images, a missing encoder, bad command lines and stop signals end
// as one "clogsim: error:" line (or the stop line) and a clean exit code,
// never as a crash, library noise on stderr or half-written files.
// The damaged PNGs are made here from a good one: cut at several offsets,
// bytes flipped in IHDR, IDAT and a CRC, a header claiming 200000 x 200000
// or 0 x 10 pixels, an IDAT stream cut short with valid CRCs, an empty file,
// a text file and a folder named like a PNG.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkNew.h>
#include <zlib.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "ImageIO.h"
#include "PngFile.h"
#include "TestSupport.h"
#include "core/Errors.h"

using namespace clogsim;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

extern char** environ;

namespace {

// A w x h RGB image of pseudo-random pixels (so that it compresses poorly and decodes slowly).
vtkSmartPointer<vtkImageData> noise(int w, int h, unsigned seed) {
  auto im = vtkSmartPointer<vtkImageData>::New();
  im->SetDimensions(w, h, 1);
  im->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(im->GetScalarPointer());
  for (std::size_t i = 0; i < static_cast<std::size_t>(w) * h * 3; ++i) {
    seed = seed * 1664525u + 1013904223u;
    p[i] = static_cast<unsigned char>(seed >> 24);
  }
  return im;
}

std::string bigEndian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// One PNG chunk with its length and a correct CRC.
std::string chunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  const auto crc = ::crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  return bigEndian(static_cast<std::uint32_t>(data.size())) + body + bigEndian(static_cast<std::uint32_t>(crc));
}

const std::string kSignature = "\x89PNG\r\n\x1a\n";

std::string header(std::uint32_t w, std::uint32_t h) {
  return chunk("IHDR", bigEndian(w) + bigEndian(h) + std::string("\x08\x02\x00\x00\x00", 5));
}

std::uint32_t readBigEndian(const std::string& b, std::size_t at) {
  auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + i])); };
  return (byte(0) << 24) | (byte(1) << 16) | (byte(2) << 8) | byte(3);
}

// The offset of the first chunk of `type` in a PNG's bytes.
std::size_t findChunk(const std::string& png, const std::string& type) {
  for (std::size_t at = 8; at + 8 <= png.size(); at += 12 + readBigEndian(png, at))
    if (png.compare(at + 4, 4, type) == 0) return at;
  FAIL("no " << type << " chunk");
  return 0;
}

// The damaged files, by name, made from the bytes of a good PNG (IHDR at 8,
// then vtkPNGWriter's tEXt chunk, one IDAT, IEND).
std::map<std::string, std::string> corpus(const std::string& good) {
  REQUIRE(good.compare(12, 4, "IHDR") == 0);
  const std::size_t idatAt = findChunk(good, "IDAT");
  const std::string idat = good.substr(idatAt + 8, readBigEndian(good, idatAt));
  const std::string ihdr = good.substr(8, 25);
  REQUIRE(idat.size() > 1000);
  std::map<std::string, std::string> c;
  for (std::size_t cut : {std::size_t{5}, std::size_t{8}, std::size_t{20}, std::size_t{33}, idatAt + 4,
                          idatAt + 8 + idat.size() / 2, good.size() - 12, good.size() - 1})
    c["cut_at_" + std::to_string(cut) + ".png"] = good.substr(0, cut);
  auto flipped = [&](std::size_t at) {
    std::string b = good;
    b[at] = static_cast<char>(b[at] ^ 0x5a);
    return b;
  };
  c["flip_signature.png"] = flipped(1);
  c["flip_ihdr_width.png"] = flipped(18);
  c["flip_idat_data.png"] = flipped(idatAt + 8 + 100);
  c["flip_iend_crc.png"] = flipped(good.size() - 1);
  // A consistent chunk structure around damaged content: the decoder has to notice.
  c["short_idat_valid_crc.png"] = kSignature + ihdr + chunk("IDAT", idat.substr(0, idat.size() / 2)) + chunk("IEND", "");
  std::string scrambled = idat;
  for (std::size_t i = 10; i < scrambled.size(); i += 97) scrambled[i] = static_cast<char>(scrambled[i] ^ 0xff);
  c["bad_idat_valid_crc.png"] = kSignature + ihdr + chunk("IDAT", scrambled) + chunk("IEND", "");
  c["huge_header.png"] = kSignature + header(200000, 200000) + chunk("IDAT", idat) + chunk("IEND", "");
  c["zero_width.png"] = kSignature + header(0, 10) + chunk("IDAT", idat) + chunk("IEND", "");
  c["no_idat.png"] = kSignature + ihdr + chunk("IEND", "");
  c["empty.png"] = "";
  c["text.png"] = "not a picture\n";
  return c;
}

// The good PNG's bytes and the damaged files written to `dir`; returns their paths.
std::vector<fs::path> writeCorpus(const fs::path& dir) {
  fs::create_directories(dir);
  render::writePng(noise(64, 48, 7), (dir / "good.png").string());
  std::vector<fs::path> files;
  for (const auto& [name, bytes] : corpus(test::readText((dir / "good.png").string()))) {
    test::writeText((dir / name).string(), bytes);
    files.push_back(dir / name);
  }
  fs::create_directories(dir / "folder.png");
  return files;
}

// Runs the binary with `args` under the environment settings `env` ("" or e.g. "CLOGSIM_VTK_VERBOSE=1").
int runWith(const std::string& env, const std::string& args, std::string* err) {
  return test::runClogsim(args, nullptr, err, env.empty() ? "" : "env " + env);
}

// Exactly one line, "clogsim: error: ...", naming `what`.
void checkOneErrorLine(const std::string& err, const std::string& what) {
  INFO(err);
  CHECK(test::lineCount(err) == 1);
  CHECK_THAT(err, StartsWith("clogsim: error: "));
  CHECK_THAT(err, Contains(what));
  CHECK_FALSE(std::regex_search(err, std::regex("[0-9]{20}")));  // no 309-digit bounds
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".partial") != std::string::npos || name.find(".mp4") != std::string::npos ||
        name.find(".ogv") != std::string::npos)
      found.push_back(name);
  }
  return found;
}

}  // namespace

TEST_CASE("readPng refuses every damaged PNG with an IoError naming it", "[render][hardening]") {
  const fs::path dir = test::tempDir("hardening-readpng");
  for (const fs::path& f : writeCorpus(dir)) {
    INFO(f.filename().string());
    CHECK_THROWS_AS(render::readPng(f.string()), IoError);
    CHECK_THROWS_WITH(render::readPng(f.string()), Contains("'" + f.string() + "' is not a readable PNG: "));
  }
  CHECK_THROWS_WITH(render::readPng((dir / "folder.png").string()), Contains("it is a folder"));
  CHECK_THROWS_WITH(render::readPng((dir / "missing.png").string()), Contains("no such file"));
  CHECK_THROWS_WITH(render::readPng((dir / "huge_header.png").string()), Contains("200000 x 200000"));
  CHECK_THROWS_WITH(render::readPng((dir / "flip_iend_crc.png").string()), Contains("bad CRC in the 'IEND' chunk"));
  for (const fs::path& f : fs::directory_iterator(dir))
    if (f.filename().string().rfind("cut_at_", 0) == 0) {
      INFO(f.filename().string());
      CHECK_THROWS_WITH(render::readPng(f.string()), Contains("truncated"));
    }
  // The good one reads back pixel for pixel.
  const auto back = render::readPng((dir / "good.png").string());
  const auto original = noise(64, 48, 7);
  REQUIRE(back->GetDimensions()[0] == 64);
  REQUIRE(back->GetDimensions()[1] == 48);
  CHECK(std::memcmp(back->GetScalarPointer(), original->GetScalarPointer(), 64 * 48 * 3) == 0);
}

TEST_CASE("compare-image and movie refuse damaged PNGs: exit 3, one line, no partial files",
          "[render][hardening][cli]") {
  const fs::path dir = test::tempDir("hardening-cli");
  std::vector<fs::path> files = writeCorpus(dir / "corpus");
  fs::create_directories(dir / "run");  // the micrograph is read before the run folder
  std::string err;
  for (const fs::path& f : files) {
    INFO(f.filename().string());
    CHECK(runWith("", "compare-image --image " + f.string() + " " + (dir / "run").string(), &err) == 3);
    checkOneErrorLine(err, f.filename().string());
    // The same file as the third of four movie frames.
    const fs::path frames = dir / ("movie_" + f.stem().string());
    fs::create_directories(frames);
    for (int k = 0; k < 4; ++k) fs::copy_file(dir / "corpus" / "good.png", frames / ("f" + std::to_string(k) + ".png"));
    fs::copy_file(f, frames / "f2.png", fs::copy_options::overwrite_existing);
    CHECK(runWith("", "movie -q " + frames.string(), &err) == 3);
    checkOneErrorLine(err, "f2.png' is not a readable PNG");
    CHECK(leftovers(frames).empty());
  }
  CHECK(runWith("", "compare-image --image " + (dir / "corpus" / "folder.png").string() + " " + (dir / "run").string(),
                &err) == 3);
  checkOneErrorLine(err, "folder.png");
}

TEST_CASE("a damaged JPEG micrograph is one line; CLOGSIM_VTK_VERBOSE=1 shows VTK's own messages",
          "[render][hardening][cli]") {
  const fs::path dir = test::tempDir("hardening-jpeg");
  fs::create_directories(dir / "run");
  vtkNew<vtkJPEGWriter> jpeg;
  jpeg->SetInputData(noise(200, 100, 3));
  jpeg->SetFileName((dir / "good.jpg").string().c_str());
  jpeg->Write();
  const std::string bytes = test::readText((dir / "good.jpg").string());
  REQUIRE(bytes.size() > 1000);
  test::writeText((dir / "cut.jpg").string(), bytes.substr(0, bytes.size() / 3));
  std::string err;
  const std::string args = "compare-image --image " + (dir / "cut.jpg").string() + " " + (dir / "run").string();
  CHECK(runWith("", args, &err) == 3);
  checkOneErrorLine(err, "cut.jpg' could not be decoded as an image");
  CHECK(runWith("CLOGSIM_VTK_VERBOSE=1", args, &err) == 3);
  INFO(err);
  CHECK(test::lineCount(err) > 1);  // VTK's warning, then ours
  CHECK_THAT(err, Contains("vtkJPEGReader"));
}

TEST_CASE("movie: a requested ffmpeg that is missing is an error, not a fallback", "[render][hardening][movie]") {
  const fs::path dir = test::tempDir("hardening-ffmpeg");
  fs::create_directories(dir / "frames");
  for (int k = 0; k < 3; ++k) render::writePng(noise(32, 32, k), (dir / "frames" / ("f" + std::to_string(k) + ".png")).string());
  test::writeText((dir / "not-executable").string(), "#!/bin/sh\n");
  std::string err;
  for (const std::string& bad : {(dir / "nonexistent").string(), (dir / "not-executable").string(), dir.string(),
                                 std::string("no-such-ffmpeg-anywhere")}) {
    INFO(bad);
    CHECK(runWith("", "movie -q " + (dir / "frames").string() + " --ffmpeg " + bad, &err) == 2);
    checkOneErrorLine(err, "--ffmpeg '" + bad + "' is not an executable file");
    CHECK(leftovers(dir / "frames").empty());
  }
  CHECK(runWith("CLOGSIM_FFMPEG=" + (dir / "nonexistent").string(), "movie -q " + (dir / "frames").string(), &err) == 2);
  checkOneErrorLine(err, "CLOGSIM_FFMPEG '");
  CHECK(leftovers(dir / "frames").empty());
}

TEST_CASE("command-line errors are one prefixed line with readable bounds", "[cli][hardening]") {
  const fs::path dir = test::tempDir("hardening-parse");
  std::string err;
  const std::map<std::string, std::string> cases = {
      {"movie " + dir.string() + " --speed 3", "--speed"},
      {"movie " + dir.string() + " --fps abc", "'abc' is not a number"},
      {"movie " + dir.string() + " --fps 0", "0 is not > 0"},
      {"movie " + dir.string() + " --fps -2", "-2 is not > 0"},
      {"render " + dir.string() + " --width 10", "10 is not in [64, 8192]"},
      {"render " + dir.string() + " --grain 0.9", "0.9 is not in [0, 0.5]"},
      {"render " + dir.string() + " --step -1", "-1 is not >= 0"},
      {"run --threads -1", "-1 is not >= 0"},
      {"bench srd -n 0", "0 is not > 0"},
      {"compare-image " + dir.string(), "--image is required"},
      {"no-such-command", "unknown command 'no-such-command'; the commands are: run, "},
      {"", "A subcommand is required"},
  };
  for (const auto& [args, what] : cases) {
    INFO(args);
    CHECK(runWith("", args, &err) == 2);
    checkOneErrorLine(err, what);
  }
}

namespace {

// Starts `clogsim args...` with stderr to `errFile`; returns its pid.
pid_t spawnClogsim(const std::vector<std::string>& args, const std::string& errFile) {
  std::vector<std::string> all{CLOGSIM_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  return pid;
}

// Waits up to `seconds` for `pid`; its wait status, or -1 (then it is killed).
int waitFor(pid_t pid, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

// Whether a process with `text` in its command line is running (the ffmpeg child).
bool processWith(const std::string& text) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string cmdline = test::readText((e.path() / "cmdline").string());
    if (cmdline.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("SIGTERM or SIGINT during clogsim movie stops it within seconds, with nothing left", "[render][hardening][movie]") {
  const fs::path dir = test::tempDir("hardening-signal");
  fs::create_directories(dir / "frames");
  render::writePng(noise(960, 540, 11), (dir / "frame.png").string());
  // 1500 frames (links to one noisy frame): tens of seconds of encoding if not stopped.
  for (int k = 0; k < 1500; ++k) fs::create_symlink(dir / "frame.png", dir / "frames" / ("f" + std::to_string(k) + ".png"));
  for (const auto& [sig, code] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    INFO("signal " << sig);
    const fs::path out = dir / ("movie" + std::to_string(sig) + ".mp4");
    const std::string errFile = (dir / "err.txt").string();
    const pid_t pid = spawnClogsim({"movie", (dir / "frames").string(), "-o", out.string()}, errFile);
    // Mid-way: once the first progress line (frame 150 of 1500) is out.
    const auto start = std::chrono::steady_clock::now();
    while (test::readText(errFile).find("movie: frame") == std::string::npos &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    REQUIRE(::kill(pid, sig) == 0);
    const auto signalled = std::chrono::steady_clock::now();
    const int status = waitFor(pid, 10.0);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
    const std::string err = test::readText(errFile);
    INFO(err << "stopped in " << took << " s");
    REQUIRE(status != -1);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == code);
    CHECK(took < 5.0);
    CHECK_THAT(err, Contains("clogsim: stopped by SIG"));
    CHECK_THAT(err, Contains("during encoding the movie"));
    CHECK(leftovers(dir).empty());
    CHECK_FALSE(processWith(out.string() + ".partial"));  // ffmpeg was killed, not orphaned
  }
}
