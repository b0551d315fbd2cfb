// smoke_driver: runs one fuzz harness (its LLVMFuzzerTestOneInput) without
// libFuzzer, so that ctest can build it with the project's own compiler and
// run a short, reproducible campaign: every seed once, then mutations of the
// seeds until --runs executions. The mutations are a small fixed menu (bit
// and byte changes, token inserts, range deletes and copies, line copies,
// splices of two seeds) drawn from a seeded SplitMix64, so a run is the same
// on every machine. There is no coverage feedback: libFuzzer does that in
// the long campaigns of scripts/fuzz.sh.
//
// usage: fuzz_smoke_NAME [--runs N] [--seed S] [--max-len BYTES] [--dump K] [--slow MS] SEED_FILE_OR_DIR...
// A crash or a failed fuzz check aborts; the handler names the execution,
// and `--dump K` writes that execution's input to smoke-input-K instead of
// running it. `--slow MS` lists every execution that took longer than MS.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

// The execution under way and the driver's own process id, for the crash
// handler: a signal handler may only read objects of static storage of type
// volatile sig_atomic_t. The process id tells the driver from the child
// processes a harness may start (scenes/isolated_call.h), which inherit the
// handler and whose crashes the harness handles itself.
volatile std::sig_atomic_t g_execution = -1;
volatile std::sig_atomic_t g_driver_pid = 0;

extern "C" void onCrash(int sig) {
  if (::getpid() != g_driver_pid) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  char buf[160];
  const int n = std::snprintf(buf, sizeof buf,
                              "smoke: execution %ld crashed (signal %d); rerun with --dump %ld to get its input\n",
                              static_cast<long>(g_execution), sig, static_cast<long>(g_execution));
  if (n > 0) static_cast<void>(::write(STDERR_FILENO, buf, static_cast<std::size_t>(n)));
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

// Tokens that the parsers give meaning to: YAML structure, numbers at the
// edges of double and integer ranges, unit suffixes, CSV separators.
const std::vector<std::string_view>& tokens() {
  static const std::vector<std::string_view> t{
      "\n", "\n- ", ": ", "- ", "[", "]", "{", "}", ",", "'", "\"", "#", "&a ", "*a", "<<: ", "!!str ", "? ", "|\n",
      "~", "null", "true", "false", "nan", ".nan", "inf", "-inf", ".inf", "1e308", "-1e308", "1e-320", "0", "-0",
      "-1", "1", "0.5", "2147483648", "-9223372036854775809", "18446744073709551616", "1e999", "_m", "_cm", "_mm",
      "_kpa", "_deg", "_s", "_kg", "name", "kind", "t_s", "file", "position_m", "\r\n", "\t", "\xEF\xBB\xBF"};
  return t;
}

std::string mutate(const std::vector<std::string>& seeds, SplitMix64& rng, std::size_t max_len) {
  std::string s = seeds[rng.below(seeds.size())];
  const std::size_t count = 1 + rng.below(4);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t at = rng.below(s.size() + 1);
    switch (rng.below(9)) {
      case 0:  // flip a bit
        if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1:  // any byte
        if (!s.empty()) s[std::min(at, s.size() - 1)] = static_cast<char>(rng.below(256));
        break;
      case 2:  // a token
      case 3: {
        const std::string_view tok = tokens()[rng.below(tokens().size())];
        s.insert(at, tok);
        break;
      }
      case 4:  // delete a range
        s.erase(at, 1 + rng.below(16));
        break;
      case 5: {  // copy a range elsewhere
        const std::size_t from = rng.below(s.size() + 1);
        const std::string piece = s.substr(from, 1 + rng.below(32));
        s.insert(rng.below(s.size() + 1), piece);
        break;
      }
      case 6: {  // copy a whole line
        const std::size_t begin = s.rfind('\n', at == 0 ? 0 : at - 1);
        const std::size_t start = begin == std::string::npos ? 0 : begin + 1;
        const std::size_t end = std::min(s.find('\n', start), s.size());
        s.insert(start, s.substr(start, end - start) + "\n");
        break;
      }
      case 7: {  // delete a whole line
        const std::size_t begin = s.rfind('\n', at == 0 ? 0 : at - 1);
        const std::size_t start = begin == std::string::npos ? 0 : begin + 1;
        const std::size_t end = s.find('\n', start);
        s.erase(start, end == std::string::npos ? std::string::npos : end - start + 1);
        break;
      }
      default: {  // splice: this seed's head, another seed's tail
        const std::string& other = seeds[rng.below(seeds.size())];
        s = s.substr(0, at) + other.substr(rng.below(other.size() + 1));
        break;
      }
    }
  }
  if (s.size() > max_len) s.resize(max_len);
  return s;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int usage() {
  std::fprintf(stderr,
               "usage: fuzz_smoke [--runs N] [--seed S] [--max-len BYTES] [--dump K] [--slow MS] SEED_FILE_OR_DIR...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  long runs = 10000;
  std::uint64_t seed = 1;
  std::size_t max_len = 1 << 16;
  long dump = -1;
  double slow_ms = -1.0;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--runs" && has_value) runs = std::atol(argv[++i]);
    else if (a == "--seed" && has_value) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--max-len" && has_value) max_len = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--dump" && has_value) dump = std::atol(argv[++i]);
    else if (a == "--slow" && has_value) slow_ms = std::atof(argv[++i]);
    else if (a.rfind("--", 0) == 0) return usage();
    else if (fs::is_directory(a)) {
      for (const auto& e : fs::recursive_directory_iterator(a)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else if (fs::is_regular_file(a)) {
      files.push_back(a);
    } else {
      std::fprintf(stderr, "smoke: no such seed file or directory: %s\n", a.c_str());
      return 2;
    }
  }
  if (files.empty() || runs < 1) return usage();
  std::sort(files.begin(), files.end());  // directory order is not portable
  std::vector<std::string> seeds;
  for (const fs::path& f : files) seeds.push_back(readFile(f).substr(0, max_len));

  g_driver_pid = static_cast<std::sig_atomic_t>(::getpid());
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, onCrash);
  SplitMix64 rng(seed);
  double slowest_s = 0.0;
  long slowest = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < runs; ++k) {
    const std::string input = k < static_cast<long>(seeds.size()) ? seeds[static_cast<std::size_t>(k)]
                                                                   : mutate(seeds, rng, max_len);
    if (dump >= 0) {
      if (k != dump) continue;
      const std::string name = "smoke-input-" + std::to_string(k);
      std::ofstream(name, std::ios::binary) << input;
      std::printf("smoke: wrote %s (%zu bytes)\n", name.c_str(), input.size());
      return 0;
    }
    g_execution = static_cast<std::sig_atomic_t>(k);
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (slow_ms >= 0.0 && dt * 1e3 > slow_ms) std::printf("smoke: execution %ld took %.1f ms\n", k, dt * 1e3);
    if (dt > slowest_s) {
      slowest_s = dt;
      slowest = k;
    }
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("smoke: %ld executions (%zu seeds, seed %llu) in %.2f s, %.0f per second; slowest: execution %ld, %.1f ms\n",
              runs, seeds.size(), static_cast<unsigned long long>(seed), total, static_cast<double>(runs) / total,
              slowest, slowest_s * 1e3);
  return 0;
}
