// A config fuzzer: mutations of valid configs (TOML text and --set values)
// through the real parse and validation path. Every case either yields a
// config whose every key lies in its range and that reads back the same, or
// a ConfigError of one line naming the problem; nothing else may escape. A
// sample also runs as `clogsim run --check` in a subprocess: exit 0 or 2,
// never a signal or a hang, one `clogsim: error:` line on refusal, and
// nothing written. The generator has a fixed seed: the cases are the same on
// every run.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "TestSupport.h"
#include "core/Errors.h"
#include "io/ConfigKeys.h"
#include "sim/State.h"

using namespace clogsim;
namespace fs = std::filesystem;

namespace {

using Rng = std::mt19937_64;

std::size_t pick(Rng& rng, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

// Values that have broken parsers: wrap-around, huge, tiny, signed zero, not numbers, empty.
const std::vector<std::string> kNasty{
    "4294967316", "4294967296", "4294967295", "2147483648", "-2147483649", "18446744073709551617",
    "9223372036854775808", "-9223372036854775809", "1e308", "-1e308", "1e400", "1e-400", "-0", "-0.0", "0",
    "nan", "-nan", "inf", "-inf", "", "1.5", "-1", "0.5", "abc", "true", "false", "\"walls\"", "1e6", "9e15",
    "9007199254740993", "0x10", "1_000", " 5", "5 ", "+3", "--3", "3e", ".", "1,5", "periodic", "mbs", "[1, 2]"};

// A value for key `k`: a nasty one, its own default, an end of its range, just outside, or inside.
std::string valueFor(const config::Key& k, Rng& rng) {
  const std::size_t kind = pick(rng, 6);
  if (kind == 0 || k.kind == config::Kind::Bool || k.kind == config::Kind::Choice || k.kind == config::Kind::Text) {
    if (kind % 2 == 1 && !k.choices.empty()) return k.choices[pick(rng, k.choices.size())];
    return kNasty[pick(rng, kNasty.size())];
  }
  if (kind == 1) return k.get(Config{});
  char buf[64];
  const double lo = k.range.lo, hi = k.range.hi;
  double v = kind == 2 ? lo : kind == 3 ? hi : kind == 4 ? std::nextafter(pick(rng, 2) ? lo : hi, pick(rng, 2) ? -1e300 : 1e300)
                                                         : lo + (hi - lo) * std::uniform_real_distribution<double>(0, 1)(rng);
  if (k.kind == config::Kind::Integer && kind == 5) v = std::floor(v);
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A few valid starting points: small boxes, with and without colloids and walls.
std::vector<Config> bases() {
  std::vector<Config> out;
  for (int i = 0; i < 4; ++i) {
    Config c = test::smallConfig(12 + 4 * i, 24 + 6 * i, i % 2 ? XBoundary::Periodic : XBoundary::Walls);
    c.run.steps = 200;
    if (i >= 2) c.colloids.count = 3 * i;
    if (i == 3) c.flow.bodyForce = 0.001;
    validate(c);
    out.push_back(c);
  }
  return out;
}

struct Case {
  std::string toml;               ///< the config file's text
  std::vector<std::string> sets;  ///< --set assignments after it
};

// One textual mutation of a TOML text: a changed value, a line dropped or
// doubled, an unknown key or section, a deep table, a cut or a stray character.
std::string mutateToml(std::string text, Rng& rng) {
  std::vector<std::string> lines;
  for (std::size_t b = 0, e; b < text.size(); b = e + 1) {
    e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    lines.push_back(text.substr(b, e - b));
  }
  const std::size_t at = pick(rng, lines.size());
  switch (pick(rng, 8)) {
    case 0:
    case 1: {
      const auto eq = lines[at].find(" = ");
      if (eq != std::string::npos) lines[at] = lines[at].substr(0, eq + 3) + kNasty[pick(rng, kNasty.size())];
      break;
    }
    case 2: lines.erase(lines.begin() + static_cast<long>(at)); break;
    case 3: lines.insert(lines.begin() + static_cast<long>(at), lines[at]); break;
    case 4: lines.insert(lines.begin() + static_cast<long>(at) + 1, pick(rng, 2) ? "no_such_key = 1" : "[nosection]"); break;
    case 5: lines.push_back(pick(rng, 2) ? "[box.inner.deeper]\nlx = 3" : "[colloids]\ncount = { a = 1 }"); break;
    case 6: lines.resize(at + 1); lines[at] = lines[at].substr(0, pick(rng, lines[at].size() + 1)); break;
    default: lines[at].insert(pick(rng, lines[at].size() + 1), 1, "=[]\"'#\\\t\x01"[pick(rng, 9)]); break;
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

Case makeCase(const std::vector<Config>& starts, Rng& rng) {
  Case c{toToml(starts[pick(rng, starts.size())]), {}};
  const auto& keys = config::keys();
  if (pick(rng, 3) == 0) c.toml = mutateToml(c.toml, rng);
  const std::size_t sets = pick(rng, 4);
  for (std::size_t i = 0; i < sets; ++i) {
    const std::size_t form = pick(rng, 12);
    const std::string key = form == 0 ? "box.nokey" : form == 1 ? "nosection.lx" : keys[pick(rng, keys.size())].name;
    c.sets.push_back(form == 2 ? key : key + "=" + valueFor(config::findKey(form < 2 ? "box.lx" : key), rng));
  }
  return c;
}

enum class Outcome { Accepted, Refused };

// Parses and validates in process; checks what an accepted config holds.
Outcome runInProcess(const Case& k, Config& c, std::string& message) {
  try {
    loadConfigText(c, k.toml, "fuzz.toml");
    for (const std::string& s : k.sets) applySetting(c, s);
    validate(c);
  } catch (const ConfigError& e) {
    message = e.what();
    return Outcome::Refused;
  }
  for (const config::Key& key : config::keys()) CHECK_NOTHROW(key.check(c));
  Config again;
  loadConfigText(again, toToml(c), "round trip");
  CHECK(toToml(again) == toToml(c));
  return Outcome::Accepted;
}

// An accepted --set of a number or integer key holds exactly the number written: nothing wrapped.
void checkNoWrap(const Case& k, const Config& c) {
  for (const std::string& s : k.sets) {
    const config::Key& key = config::findKey(s.substr(0, s.find('=')));
    if (key.kind != config::Kind::Number && key.kind != config::Kind::Integer) continue;
    const std::string value = s.substr(s.find('=') + 1);
    bool last = true;  // a later --set of the same key wins
    for (auto it = std::find(k.sets.begin(), k.sets.end(), s) + 1; it != k.sets.end(); ++it)
      last = last && it->substr(0, it->find('=')) != key.name;
    if (last) CHECK(key.value(c) == std::strtod(value.c_str(), nullptr));
  }
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// The same case as `clogsim run --check`, killed after 60 s; returns the exit
// code (-1 when a signal ended it, 124 or 137 when the timeout did).
int runSubprocess(const Case& k, const std::string& dir, std::string& err) {
  const fs::path file = fs::path(dir) / "fuzz.toml", out = fs::path(dir) / "out", errFile = fs::path(dir) / "err";
  test::writeText(file.string(), k.toml);
  std::string cmd = "timeout -s KILL 60 " + std::string(CLOGSIM_BINARY) + " run --check -q -o " + out.string() +
                    " -c " + file.string();
  for (const std::string& s : k.sets) cmd += " --set " + shellQuote(s);
  const int status = std::system((cmd + " >/dev/null 2>" + errFile.string() + " </dev/null").c_str());
  err = test::readText(errFile.string());
  CHECK_FALSE(fs::exists(out));  // --check writes nothing, accepted or not
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("config fuzzer: mutated configs are accepted in range or refused in one line", "[fuzz][config]") {
  const auto t0 = std::chrono::steady_clock::now();
  Rng rng(20240611);
  const std::vector<Config> starts = bases();
  const std::string dir = test::tempDir("fuzz-config");
  constexpr int kCases = 1000, kEverySubprocess = 33;
  int accepted = 0, refused = 0, built = 0, subprocesses = 0;
  for (int i = 0; i < kCases; ++i) {
    const Case k = makeCase(starts, rng);
    Config c;
    std::string message;
    INFO("case " << i << "\n--- toml ---\n" << k.toml << "--- sets ---\n" << [&] {
      std::string s;
      for (const std::string& x : k.sets) s += x + "\n";
      return s;
    }());
    const Outcome o = runInProcess(k, c, message);
    (o == Outcome::Accepted ? accepted : refused)++;
    if (o == Outcome::Refused) {
      CHECK_FALSE(message.empty());
      CHECK(message.find('\n') == std::string::npos);
    } else {
      checkNoWrap(k, c);
      // Small accepted boxes are set up for real: insertion and relocation end, or refuse with a ConfigError.
      if (solventParticleCount(c) <= 100000 && colloidCount(c) <= 2000 && built < 150) {
        ++built;
        try {
          (void)makeInitialState(c);
        } catch (const ConfigError&) {
        }
      }
    }
    if (i % kEverySubprocess == 0) {
      ++subprocesses;
      std::string err;
      const int rc = runSubprocess(k, dir, err);
      INFO("stderr: " << err << "in-process: " << message);
      CHECK(rc == (o == Outcome::Accepted ? 0 : 2));  // -1: a signal; 124 would be a hang of the timeout
      if (rc == 2) {
        CHECK(err.rfind("clogsim: error: ", 0) == 0);
        CHECK(test::lineCount(err) == 1);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("config fuzzer: %d cases (%d accepted, %d refused; %d set up, %d as clogsim run --check) in %.1f s\n",
              kCases, accepted, refused, built, subprocesses, seconds);
  CHECK(accepted > 50);  // the mutations keep some configs valid...
  CHECK(refused > 300);  // ...and refuse many
  CHECK(seconds < 60.0);
}
