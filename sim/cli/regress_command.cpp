#include "sim/cli/regress_command.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "scenes/batch.h"
#include "scenes/diagnostic.h"
#include "scenes/yaml_document.h"
#include "sim/run/batch_run.h"
#include "sim/run/regress_check.h"
#include "sim/run/summary.h"

namespace vine::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitMiss = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

using Row = sim::MetricVerdict;

std::string formatNumber(double v) { return fmt::format("{}", v); }

std::string defaultJunitPath(const std::string& cases) {
  fs::path p(cases);
  return (p.parent_path() / (p.stem().string() + ".junit.xml")).string();
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string junitXml(const std::string& suite, const std::vector<Row>& rows, const std::vector<double>& case_wall_s,
                     const std::vector<std::string>& case_names) {
  const auto failures = std::count_if(rows.begin(), rows.end(), [](const Row& r) { return !r.pass; });
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += fmt::format("<testsuites name=\"vinesim regress\" tests=\"{}\" failures=\"{}\">\n", rows.size(), failures);
  for (std::size_t c = 0; c < case_names.size(); ++c) {
    std::vector<const Row*> mine;
    for (const Row& r : rows) {
      if (r.case_name == case_names[c]) mine.push_back(&r);
    }
    const auto f = std::count_if(mine.begin(), mine.end(), [](const Row* r) { return !r->pass; });
    x += fmt::format("  <testsuite name=\"{}.{}\" tests=\"{}\" failures=\"{}\" time=\"{:.3f}\">\n", xmlEscape(suite),
                     xmlEscape(case_names[c]), mine.size(), f, case_wall_s[c]);
    for (const Row* r : mine) {
      x += fmt::format("    <testcase classname=\"{}.{}\" name=\"{}\"", xmlEscape(suite), xmlEscape(r->case_name),
                       xmlEscape(r->metric));
      if (r->pass) {
        x += "/>\n";
      } else {
        const std::string msg = fmt::format("{}: got {}, golden {}, tolerance {}{}", r->metric, r->got,
                                            r->golden_shown, formatNumber(r->tolerance), r->note);
        x += fmt::format(">\n      <failure message=\"{}\" type=\"metric\">{}</failure>\n    </testcase>\n",
                         xmlEscape(msg), xmlEscape(msg));
      }
    }
    x += "  </testsuite>\n";
  }
  x += "</testsuites>\n";
  return x;
}

void printTable(const std::vector<Row>& rows, bool misses_only) {
  std::size_t wc = 4, wm = 6, wg = 6, wv = 3, wt = 9;
  for (const Row& r : rows) {
    wc = std::max(wc, r.case_name.size());
    wm = std::max(wm, r.metric.size());
    wg = std::max(wg, r.golden_shown.size());
    wv = std::max(wv, r.got.size());
    wt = std::max(wt, formatNumber(r.tolerance).size());
  }
  fmt::print("{:<{}}  {:<{}}  {:>{}}  {:>{}}  {:>{}}  {}\n", "case", wc, "metric", wm, "golden", wg, "got", wv,
             "tolerance", wt, "verdict");
  for (const Row& r : rows) {
    if (misses_only && r.pass) continue;
    fmt::print("{:<{}}  {:<{}}  {:>{}}  {:>{}}  {:>{}}  {}\n", r.case_name, wc, r.metric, wm, r.golden_shown, wg,
               r.got, wv, formatNumber(r.tolerance), wt, r.pass ? "ok" : "MISS");
  }
}

// ---- --update: a textual edit of the golden values -------------------------
//
// yaml-cpp cannot write a file back with its comments, so the file is not
// re-emitted. Instead the Document tree (scenes/yaml_document.h) gives the
// 1-based line:col where each golden scalar starts; the scalar's source text
// is the node's text (goldens are plain numbers or booleans), so the span
// [col, col + text length) on that line is replaced by the new value and
// every other byte of the file, comments and order included, stays as it
// was. Each span is checked to hold the old text before anything is written.

struct Edit {
  int line = 0;  // 1-based
  int col = 0;   // 1-based
  std::string old_text;
  std::string new_text;
};

// The golden value written back: booleans stay booleans; numbers keep two
// more decimals than the tolerance resolves (so the rounding is 1% of the
// tolerance or less), or all digits (shortest round-trip) for tolerance 0.
std::string goldenText(double value, double tolerance, bool boolean) {
  if (boolean) return value != 0.0 ? "true" : "false";
  if (tolerance <= 0.0) return formatNumber(value);
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(tolerance))) + 2, 0, 17);
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// The character at 1-based line:col of text ('"' when out of range: the edit's check then reports it).
char quoteAt(const std::string& text, int line, int col) {
  std::size_t at = 0;
  for (int l = 1; l < line && at != std::string::npos; ++l) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  if (at == std::string::npos) return '"';
  at += static_cast<std::size_t>(col - 1);
  return at < text.size() ? text[at] : '"';
}

// Applies the edits to the text; returns an error message or "".
std::string applyEdits(std::string& text, std::vector<Edit> edits) {
  std::vector<std::size_t> line_start{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_start.push_back(i + 1);
  }
  std::sort(edits.begin(), edits.end(),
            [](const Edit& a, const Edit& b) { return a.line != b.line ? a.line > b.line : a.col > b.col; });
  for (const Edit& e : edits) {
    if (e.line < 1 || static_cast<std::size_t>(e.line) > line_start.size()) return fmt::format("line {} out of range", e.line);
    const std::size_t at = line_start[static_cast<std::size_t>(e.line - 1)] + static_cast<std::size_t>(e.col - 1);
    if (text.compare(at, e.old_text.size(), e.old_text) != 0) {
      return fmt::format("{}:{}: expected the golden value '{}' there", e.line, e.col, e.old_text);
    }
    text.replace(at, e.old_text.size(), e.new_text);
  }
  return {};
}

}  // namespace

int regressCases(const RegressOptions& options, const std::string& vinesim_version) {
  auto loaded = scenes::loadCaseFile(options.cases);
  if (!loaded.ok()) {
    for (const auto& d : loaded.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
    return kExitBadInput;
  }
  const auto& cases = loaded.value->cases;
  const std::string golden_dir = sim::goldenDirectory(options.cases);

  // Reference tip paths stored by an earlier --update (not read by --update, which replaces them).
  std::vector<std::optional<sim::TipPath>> references(cases.size());
  if (!options.update) {
    auto loaded_refs = sim::loadReferenceTipPaths(options.cases, cases);
    if (!loaded_refs.ok()) {
      for (const auto& d : loaded_refs.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
      return kExitBadInput;
    }
    references = std::move(*loaded_refs.value);
  }

  std::vector<sim::BatchRunResult> results(cases.size());
  sim::runParallel(cases.size(), std::max(1U, options.jobs), [&](std::size_t i) {
    results[i] = sim::runToEnd(cases[i].run, references[i] ? &*references[i] : nullptr, vinesim_version);
  });

  bool diverged = false;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& r = results[i];
    if (r.exit_code == kExitBadInput) {
      for (const auto& d : r.diagnostics) fmt::print(stderr, "{}\n", scenes::formatDiagnostic(d));
      return kExitBadInput;
    }
    if (r.exit_code == kExitDiverged) {
      fmt::print(stderr, "vinesim: error: case '{}': {}\n", cases[i].name, r.error);
      diverged = true;
    }
  }

  std::vector<Row> rows;
  std::vector<double> wall(cases.size(), 0.0);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    names.push_back(cases[i].name);
    if (auto w = sim::metricValue(results[i].summary, "wall_time_s")) wall[i] = *w;
    const std::vector<Row> verdicts = sim::checkCase(cases[i], results[i]);
    rows.insert(rows.end(), verdicts.begin(), verdicts.end());
  }

  const std::size_t misses = static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return !r.pass; }));
  if (!options.quiet || misses > 0) printTable(rows, options.quiet);

  const std::string junit = options.junit.empty() ? defaultJunitPath(options.cases) : options.junit;
  try {
    sim::writeFileAtomically(junit, junitXml(fs::path(options.cases).stem().string(), rows, wall, names));
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}:1:1: error: cannot write the JUnit report: {}\n", junit, e.what());
    return kExitBadInput;
  }

  if (options.update) {
    if (diverged) {
      fmt::print(stderr, "vinesim: error: not updating {}: a case failed\n", options.cases);
      return kExitDiverged;
    }
    // Golden marks from the same file the loader read.
    auto doc = scenes::parseYamlFile(options.cases);
    std::ifstream in(options.cases, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    std::vector<Edit> edits;
    const scenes::Node* list = doc.ok() ? doc.value->find("cases") : nullptr;
    std::size_t k = 0;
    int skipped = 0;
    for (std::size_t i = 0; list != nullptr && i < list->items.size() && i < cases.size(); ++i) {
      const scenes::Node* metrics = list->items[i].find("metrics");
      for (std::size_t j = 0; metrics != nullptr && j < metrics->items.size(); ++j, ++k) {
        const scenes::Node* g = metrics->items[j].find("golden");
        const Row& row = rows[k];
        const bool have = row.exact ? row.got != "null" : row.value.has_value();
        if (g == nullptr || !have) {
          fmt::print(stderr, "{}:{}:{}: warning: case '{}' metric '{}' is {}: golden value kept\n", options.cases,
                     g ? g->mark.line : 1, g ? g->mark.col : 1, row.case_name, row.metric, row.got);
          ++skipped;
          continue;
        }
        if (row.exact) {
          // A quoted golden keeps its quotes: the span starts at the quote the mark points to.
          const std::string q = g->quoted ? std::string(1, quoteAt(text, g->mark.line, g->mark.col)) : "";
          edits.push_back(Edit{g->mark.line, g->mark.col, q + g->text + q, q + row.got + q});
          continue;
        }
        const bool boolean = !g->quoted && (g->text == "true" || g->text == "false");
        edits.push_back(Edit{g->mark.line, g->mark.col, g->text, goldenText(*row.value, row.tolerance, boolean)});
      }
    }
    if (k != rows.size()) {
      fmt::print(stderr, "{}:1:1: error: the file changed while the cases ran; not updated\n", options.cases);
      return kExitBadInput;
    }
    if (const std::string err = applyEdits(text, edits); !err.empty()) {
      fmt::print(stderr, "{}:{}: error: cannot update in place\n", options.cases, err);
      return kExitBadInput;
    }
    try {
      fs::create_directories(golden_dir);
      for (std::size_t i = 0; i < cases.size(); ++i) {
        sim::writeFileAtomically(sim::referenceTipPathFile(options.cases, cases[i].name),
                                 sim::formatTipPathCsv(results[i].tip_path));
      }
      sim::writeFileAtomically(options.cases, text);
    } catch (const std::exception& e) {
      fmt::print(stderr, "vinesim: error: {}\n", e.what());
      return kExitBadInput;
    }
    fmt::print("regress: updated {} golden values in {} ({} kept), reference tip paths in {}\n", edits.size(),
               options.cases, skipped, golden_dir);
    return kExitOk;
  }

  fmt::print("regress: {} cases, {} metrics, {} {}; JUnit report {}\n", cases.size(), rows.size(), misses,
             misses == 1 ? "miss" : "misses", junit);
  if (diverged) return kExitDiverged;
  return misses > 0 ? kExitMiss : kExitOk;
}

}  // namespace vine::cli
