// `vinesim bench SCENE.yaml [--robot ...] [--teleop ...] [--set ...]... [--duration S] [--repeat N]
// [--json FILE] [--plot FILE.png] [--no-baseline]` and `vinesim bench --compare A.json B.json`:
// the step rate of any scene and where the time goes (sim/run/bench_run.h, sim/run/bench_report.h), printed
// as tables, optionally written as JSON (docs/outputs.md), with the cost per simulated second drawn by gnuplot;
// and the ratios between two such JSON reports.
//
// Exit code: 0 done, 2 bad input (one `file:line:col: error:` line each), 3 a repeat diverged (the report of
// what ran is still printed and written).
#pragma once

#include <string>
#include <vector>

namespace vine::cli {

struct BenchOptions {
  std::string scene;
  std::string robot;                 // --robot PRESET|FILE ("" = the scene's)
  std::string teleop;                // --teleop FILE ("" = the scene's)
  std::vector<std::string> sets;     // --set PATH=VALUE, in order
  double duration_s = 0.0;           // --duration (<= 0: the scene's)
  int repeats = 1;                   // --repeat
  std::string json;                  // --json FILE ("" = none)
  std::string plot;                  // --plot FILE.png ("" = out/<scene name>/bench_cost.png)
  bool baseline = true;              // --no-baseline clears it
  std::vector<std::string> compare;  // --compare A.json B.json
  bool quiet = false;                // no progress line
};

int benchScene(const BenchOptions& options, const std::string& vinesim_version, const std::string& build_type);
int compareBench(const std::string& a_path, const std::string& b_path);

}  // namespace vine::cli
