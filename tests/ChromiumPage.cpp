#include "ChromiumPage.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace clogsim::test {
namespace fs = std::filesystem;
namespace {

// ---- just enough JSON: the protocol's messages are flat enough to find a
// key's first value by its text ----

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

// The string value of the first "key": "..." at or after `from`, unescaped; "" if none.
std::string stringField(const std::string& msg, const std::string& key, std::size_t from = 0) {
  const std::string pat = "\"" + key + "\":\"";
  const std::size_t at = msg.find(pat, from);
  if (at == std::string::npos) return "";
  std::string v;
  for (std::size_t i = at + pat.size(); i < msg.size() && msg[i] != '"'; ++i) {
    if (msg[i] != '\\' || i + 1 >= msg.size()) {
      v += msg[i];
      continue;
    }
    const char e = msg[++i];
    if (e == 'n') v += '\n';
    else if (e == 't') v += '\t';
    else if (e == 'u' && i + 4 < msg.size()) {
      const long code = std::strtol(msg.substr(i + 1, 4).c_str(), nullptr, 16);
      v += code < 128 ? static_cast<char>(code) : '?';
      i += 4;
    } else v += e;  // \" \\ \/
  }
  return v;
}

// The number after the first "key": at or after `from`; -1 if none.
long numberField(const std::string& msg, const std::string& key, std::size_t from = 0) {
  const std::string pat = "\"" + key + "\":";
  const std::size_t at = msg.find(pat, from);
  if (at == std::string::npos) return -1;
  return std::strtol(msg.c_str() + at + pat.size(), nullptr, 10);
}

std::string base64Decode(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  int bits = 0, acc = 0;
  for (char c : in) {
    const int v = value(c);
    if (v < 0) continue;  // '=' padding, line breaks
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

class Browser {
 public:
  Browser(const std::string& program, const std::string& profile, const std::string& log, double timeout)
      : deadline_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                         std::chrono::duration<double>(timeout))) {
    int toChild[2], fromChild[2];
    if (::pipe2(toChild, O_CLOEXEC) != 0 || ::pipe2(fromChild, O_CLOEXEC) != 0)
      throw std::runtime_error("cannot create pipes");
    // Above the child's 3 and 4, so that putting one end there cannot overwrite the other.
    for (int* fd : {&toChild[0], &toChild[1], &fromChild[0], &fromChild[1]}) {
      const int high = ::fcntl(*fd, F_DUPFD_CLOEXEC, 10);
      ::close(*fd);
      *fd = high;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, toChild[0], 3);    // commands in
    posix_spawn_file_actions_adddup2(&fa, fromChild[1], 4);  // answers out
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> args = {program,
                                     "--headless",
                                     "--no-sandbox",
                                     "--disable-gpu",
                                     "--disable-quic",
                                     "--no-first-run",
                                     "--disable-background-networking",
                                     "--disable-component-update",
                                     "--disable-sync",
                                     "--disable-extensions",
                                     "--hide-scrollbars",
                                     "--user-data-dir=" + profile,
                                     "--remote-debugging-pipe",
                                     "about:blank"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawnp(&pid_, program.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    ::close(toChild[0]);
    ::close(fromChild[1]);
    out_ = toChild[1];
    in_ = fromChild[0];
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error("cannot start '" + program + "': " + std::strerror(rc) +
                               " (install Debian's chromium: .ci/install-deps.sh)");
    }
  }
  ~Browser() {
    if (out_ >= 0) ::close(out_);
    if (in_ >= 0) ::close(in_);
    if (pid_ > 0) {
      // Browser.close was sent on success; give it a moment, then end it (our own child).
      for (int i = 0; i < 50; ++i) {
        if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
        ::usleep(100000);
      }
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Browser(const Browser&) = delete;
  Browser& operator=(const Browser&) = delete;

  /// Sends a command; returns its id.
  long send(const std::string& method, const std::string& params = "{}", const std::string& session = "") {
    const long id = ++lastId_;
    std::string msg = "{\"id\":" + std::to_string(id) + ",\"method\":" + quote(method) + ",\"params\":" + params;
    if (!session.empty()) msg += ",\"sessionId\":" + quote(session);
    msg += "}";
    msg.push_back('\0');
    for (std::size_t done = 0; done < msg.size();) {
      const ssize_t n = ::write(out_, msg.data() + done, msg.size() - done);
      if (n <= 0) throw std::runtime_error("Chromium closed its command pipe (see its log)");
      done += static_cast<std::size_t>(n);
    }
    return id;
  }

  /// The next message (an event or an answer).
  std::string next() {
    for (;;) {
      const std::size_t end = buffer_.find('\0');
      if (end != std::string::npos) {
        std::string m = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return m;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - std::chrono::steady_clock::now());
      if (left.count() <= 0) throw std::runtime_error("Chromium did not answer in time");
      pollfd p{in_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[65536];
      const ssize_t n = ::read(in_, chunk, sizeof chunk);
      if (n <= 0) throw std::runtime_error("Chromium closed its answer pipe (see its log)");
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  /// Waits for the answer to `id`, handing every event to `onEvent`; throws on a protocol error.
  template <class F>
  std::string await(long id, F&& onEvent) {
    const std::string prefix = "{\"id\":" + std::to_string(id) + ",";
    for (;;) {
      std::string m = next();
      if (m.rfind(prefix, 0) == 0) {
        if (m.compare(prefix.size(), 8, "\"error\":") == 0)
          throw std::runtime_error("DevTools error: " + stringField(m, "message"));
        return m;
      }
      if (m.rfind("{\"method\":", 0) == 0) onEvent(m);
    }
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1, in_ = -1;
  long lastId_ = 0;
  std::string buffer_;
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace

PageCheck loadInChromium(const std::string& htmlFile, const std::string& screenshot, int width,
                         double timeoutSeconds) {
  PageCheck check;
  const char* env = std::getenv("CLOGSIM_CHROMIUM");
  const std::string program = env && *env ? env : "chromium";
  const fs::path work = fs::temp_directory_path() / ("clogsim-chromium-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work / "profile");
  try {
    Browser b(program, (work / "profile").string(), (work / "chromium.log").string(), timeoutSeconds);
    std::map<std::string, std::string> urls;  // request id -> url
    bool loaded = false;
    auto onEvent = [&](const std::string& m) {
      const std::string method = stringField(m, "method");
      if (method == "Network.requestWillBeSent") {
        const std::size_t req = m.find("\"request\":");
        urls[stringField(m, "requestId")] = stringField(m, "url", req == std::string::npos ? 0 : req);
      } else if (method == "Network.loadingFailed") {
        check.failedRequests.push_back(urls[stringField(m, "requestId")] + ": " + stringField(m, "errorText"));
      } else if (method == "Log.entryAdded") {
        if (stringField(m, "level") == "error") check.errors.push_back("log: " + stringField(m, "text"));
      } else if (method == "Runtime.consoleAPICalled") {
        if (stringField(m, "type") == "error") check.errors.push_back("console.error: " + stringField(m, "value"));
      } else if (method == "Runtime.exceptionThrown") {
        check.errors.push_back("exception: " + stringField(m, "text") + " " + stringField(m, "description"));
      } else if (method == "Page.loadEventFired") {
        loaded = true;
      }
    };
    const std::string target = stringField(b.await(b.send("Target.createTarget", "{\"url\":\"about:blank\"}"), onEvent), "targetId");
    const std::string session = stringField(
        b.await(b.send("Target.attachToTarget", "{\"targetId\":" + quote(target) + ",\"flatten\":true}"), onEvent),
        "sessionId");
    for (const char* domain : {"Page.enable", "Runtime.enable", "Log.enable", "Network.enable"})
      b.await(b.send(domain, "{}", session), onEvent);
    b.await(b.send("Emulation.setDeviceMetricsOverride",
                   "{\"width\":" + std::to_string(width) + ",\"height\":900,\"deviceScaleFactor\":1,\"mobile\":false}",
                   session),
            onEvent);
    const std::string url = "file://" + fs::absolute(htmlFile).lexically_normal().string();
    b.await(b.send("Page.navigate", "{\"url\":" + quote(url) + "}", session), onEvent);
    while (!loaded) onEvent(b.next());
    auto evaluate = [&](const std::string& expression) {
      return b.await(b.send("Runtime.evaluate", "{\"expression\":" + quote(expression) + ",\"returnByValue\":true}",
                            session),
                     onEvent);
    };
    check.images = static_cast<int>(numberField(evaluate("document.images.length"), "value"));
    check.title = stringField(evaluate("document.title"), "value");
    const std::string broken = stringField(
        evaluate("Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
                 ".map(i => i.getAttribute('src')).join('\\n')"),
        "value");
    std::istringstream lines(broken);
    for (std::string l; std::getline(lines, l);)
      if (!l.empty()) check.brokenImages.push_back(l);
    check.pageHeight =
        static_cast<int>(numberField(evaluate("document.documentElement.scrollHeight"), "value"));
    const int height = std::max(300, std::min(check.pageHeight, 16000));
    b.await(b.send("Emulation.setDeviceMetricsOverride",
                   "{\"width\":" + std::to_string(width) + ",\"height\":" + std::to_string(height) +
                       ",\"deviceScaleFactor\":1,\"mobile\":false}",
                   session),
            onEvent);
    const std::string shot = b.await(b.send("Page.captureScreenshot", "{\"format\":\"png\"}", session), onEvent);
    const std::string png = base64Decode(stringField(shot, "data"));
    if (png.size() < 8 || png.compare(1, 3, "PNG") != 0) throw std::runtime_error("the screenshot is not a PNG");
    std::ofstream(screenshot, std::ios::binary) << png;
    b.send("Browser.close");
  } catch (const std::exception& e) {
    check.failure = e.what();
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  return check;
}

}  // namespace clogsim::test
