#include "sim/cli/sweep_command.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "scenes/batch.h"
#include "scenes/diagnostic.h"
#include "sim/run/batch_run.h"
#include "sim/cli/run_command.h"
#include "sim/run/summary.h"
#include "sim/run/sweep_table.h"

namespace vine::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

// "I/N" with 0 <= I < N.
bool parseShard(const std::string& s, std::size_t& index, std::size_t& count) {
  const auto slash = s.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == s.size()) return false;
  const std::string a = s.substr(0, slash), b = s.substr(slash + 1);
  if (a.find_first_not_of("0123456789") != std::string::npos || b.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  if (a.size() > 9 || b.size() > 9) return false;
  index = std::stoul(a);
  count = std::stoul(b);
  return count > 0 && index < count;
}

// Uniform integer in [0, n) from the generator's raw 64-bit output
// (rejection sampling: the library's distributions are not specified
// bit-for-bit, and the selection must be the same everywhere).
std::uint64_t uniformBelow(std::mt19937_64& gen, std::uint64_t n) {
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x = gen();
  while (x >= limit) x = gen();
  return x % n;
}

std::vector<std::size_t> sampleRuns(std::size_t total, std::size_t k, std::uint64_t seed) {
  std::vector<std::size_t> all(total);
  for (std::size_t i = 0; i < total; ++i) all[i] = i;
  std::mt19937_64 gen(seed);
  for (std::size_t i = 0; i < k; ++i) {  // partial Fisher-Yates: the first k are the sample
    const std::size_t j = i + static_cast<std::size_t>(uniformBelow(gen, total - i));
    std::swap(all[i], all[j]);
  }
  all.resize(k);
  std::sort(all.begin(), all.end());
  return all;
}

json runIdentity(const scenes::SweepRun& run, std::size_t index) {
  json overrides = json::array();
  for (const auto& o : run.run.overrides) overrides.push_back({{"path", o.path}, {"value", o.value}});
  return {{"name", run.name},       {"index", index},        {"scene", run.run.scene},
          {"robot", run.run.robot}, {"teleop", run.run.teleop}, {"overrides", overrides}};
}

// The summary on disk when it is complete and belongs to this run.
std::optional<json> finishedSummary(const std::string& path, const json& identity) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    json j = json::parse(in);
    if (!j.is_object() || j.value("incomplete", true) || !j.contains("state_hash")) return std::nullopt;
    if (!j.contains("sweep_run") || j["sweep_run"] != identity) return std::nullopt;
    return j;
  } catch (const json::exception&) {
    return std::nullopt;  // half-written or foreign: run it again
  }
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Written through a temporary name unique to this process, so that shards
// sharing DIR never write the same temporary file; rename is atomic.
void writeShared(const std::string& path, const std::string& text) {
  const std::string tmp = fmt::format("{}.tmp-{}", path, static_cast<long>(getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    out << text;
    if (!out.flush()) throw std::runtime_error(path + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": " + ec.message());
}

}  // namespace

int sweepRuns(const SweepOptions& options, const std::string& vinesim_version) {
  std::size_t shard_index = 0, shard_count = 1;
  if (!options.shard.empty() && !parseShard(options.shard, shard_index, shard_count)) {
    fmt::print(stderr, "--shard:1:1: error: expected I/N with 0 <= I < N, got '{}'\n", options.shard);
    return kExitBadInput;
  }
  auto loaded = scenes::loadSweepFile(options.sweep);
  if (!loaded.ok()) {
    for (const auto& d : loaded.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    return kExitBadInput;
  }
  const scenes::SweepFile& sweep = *loaded.value;
  if (options.sample > sweep.runs.size()) {
    fmt::print(stderr, "--sample:1:1: error: {} samples asked, the sweep has {} runs\n", options.sample,
               sweep.runs.size());
    return kExitBadInput;
  }
  std::vector<std::size_t> selection(sweep.runs.size());
  for (std::size_t i = 0; i < selection.size(); ++i) selection[i] = i;
  if (options.sample > 0) selection = sampleRuns(sweep.runs.size(), options.sample, options.seed);
  std::vector<std::size_t> mine;
  for (std::size_t p = 0; p < selection.size(); ++p) {
    if (p % shard_count == shard_index) mine.push_back(selection[p]);
  }

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    fmt::print(stderr, "{}:1:1: error: cannot create the output directory: {}\n", options.out_dir, ec.message());
    return kExitBadInput;
  }
  auto summaryPath = [&](std::size_t i) {
    return (fs::path(options.out_dir) / sim::safeRunName(sweep.runs[i].name) / "summary.json").string();
  };

  // Resume: finished runs are skipped.
  std::vector<std::size_t> todo;
  std::size_t skipped = 0;
  for (std::size_t i : mine) {
    if (finishedSummary(summaryPath(i), runIdentity(sweep.runs[i], i))) {
      ++skipped;
    } else {
      todo.push_back(i);
    }
  }
  const unsigned hw = std::max(1U, std::thread::hardware_concurrency());
  const unsigned jobs = options.jobs > 0 ? options.jobs : hw;
  if (!options.quiet) {
    fmt::print(stderr, "sweep {}: {} runs, {} in this shard, {} finished before, {} to run on {} threads\n", sweep.name,
               selection.size(), mine.size(), skipped, todo.size(), jobs);
  }

  std::mutex mutex;  // guards done, failures and the progress lines
  std::size_t done = 0;
  std::size_t interrupted = 0;
  std::vector<std::string> failures;
  std::vector<scenes::Diagnostic> bad_input;
  // SIGINT / SIGTERM: the runs under way stop and are written marked
  // incomplete, the others are not started; a second call resumes them.
  const InterruptFlag interrupt;
  const std::function<bool()> stop = [&interrupt] { return interrupt.raised(); };
  sim::runParallel(todo.size(), jobs, [&](std::size_t k) {
    if (interrupt.raised()) return;
    const std::size_t i = todo[k];
    sim::BatchRunResult r = sim::runToEnd(sweep.runs[i].run, nullptr, vinesim_version, stop);
    if (r.exit_code == kExitBadInput) {
      std::lock_guard<std::mutex> lock(mutex);
      bad_input.insert(bad_input.end(), r.diagnostics.begin(), r.diagnostics.end());
      return;
    }
    r.summary["sweep_run"] = runIdentity(sweep.runs[i], i);
    if (!r.error.empty()) r.summary["error"] = r.error;
    const std::string path = summaryPath(i);
    fs::create_directories(fs::path(path).parent_path());
    sim::writeFileAtomically(path, r.summary.dump(2) + "\n");
    std::lock_guard<std::mutex> lock(mutex);
    if (r.interrupted) {
      ++interrupted;
      return;
    }
    ++done;
    if (r.exit_code != kExitOk) failures.push_back(sweep.runs[i].name + ": " + r.error);
    if (!options.quiet) {
      fmt::print(stderr, "[{}/{}] {}: {} ({:.1f} s)\n", done, todo.size(), sweep.runs[i].name,
                 r.summary.value("status", std::string("?")), r.summary.value("wall_time_s", 0.0));
    }
  });
  if (!bad_input.empty()) {
    for (const auto& d : bad_input) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    return kExitBadInput;
  }

  // Combined tables from every summary of the selection on disk (this
  // shard's and the others'), so that the last shard, or a final run
  // without --shard that only resumes, leaves the whole table.
  std::vector<const scenes::SweepRun*> selected;
  for (std::size_t i : selection) selected.push_back(&sweep.runs[i]);
  const std::vector<std::string> override_cols = sim::sweepOverrideColumns(selected);
  const std::vector<std::string> metric_cols = sim::sweepMetricColumns(sweep.metrics);
  std::string csv = "run,status";
  for (const auto& c : override_cols) csv += "," + csvField(c);
  for (const auto& c : metric_cols) csv += "," + csvField(c);
  csv += "\n";
  json table = json::array();
  std::size_t missing = 0;
  bool any_failed = !failures.empty();
  for (std::size_t i : selection) {
    const auto summary = finishedSummary(summaryPath(i), runIdentity(sweep.runs[i], i));
    if (!summary) {
      ++missing;
      continue;
    }
    const std::string status = summary->value("status", std::string("?"));
    any_failed = any_failed || status == "diverged";
    csv += csvField(sweep.runs[i].name) + "," + status;
    for (const auto& c : override_cols) csv += "," + csvField(sim::overrideValue(sweep.runs[i], c));
    for (const auto& c : metric_cols) csv += "," + csvField(sim::metricText(*summary, c));
    csv += "\n";
    table.push_back(sim::sweepResultRow(sweep.runs[i], *summary, override_cols, metric_cols));
  }
  // Wall-clock fields stay in the per-run summaries: the tables hold only
  // what the simulation decides, so they are byte-identical for any --jobs.
  const json results{{"sweep", sweep.name},         {"sweep_file", options.sweep}, {"runs_selected", selection.size()},
                     {"runs_missing", missing},     {"incomplete", interrupt.raised()},
                     {"columns", metric_cols},      {"runs", table}};
  try {
    writeShared((fs::path(options.out_dir) / "results.csv").string(), csv);
    writeShared((fs::path(options.out_dir) / "results.json").string(), results.dump(2) + "\n");
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}:1:1: error: {}\n", options.out_dir, e.what());
    return kExitBadInput;
  }
  for (const auto& f : failures) fmt::print(stderr, "vinesim: error: {}\n", f);
  if (interrupt.raised()) {
    fmt::print(stderr, "sweep {}: interrupted: ran {}, stopped {} under way (kept, marked incomplete), {} not started; "
                       "run the same command again to resume\n",
               sweep.name, done, interrupted, todo.size() - done - interrupted);
  }
  if (!options.quiet) {
    fmt::print("sweep {}: ran {}, skipped {} finished; results {}/results.csv ({} of {} runs{})\n", sweep.name, done,
               skipped, options.out_dir, selection.size() - missing, selection.size(),
               missing > 0 ? ", the others are in other shards or not run yet" : "");
  }
  return any_failed ? kExitDiverged : kExitOk;
}

}  // namespace vine::cli
