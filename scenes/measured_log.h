// measured_log: a measured-input log, the CSV a rig records (`vinesim run
// --inputs LOG.csv`, `vinesim fit`), read into SI columns with file:line:col
// diagnostics. Format: docs/file-formats.md "Measured-input log".
//
// Every column name is a known quantity with a unit suffix, as in the YAML
// files (`p_body_kpa`, `p_body_psi`, `length_mm`). Inputs: time `t` (required,
// strictly increasing), body pressure `p_body` (required), the actuator
// pressures `p_act1..3`, and at most one of motor voltage `motor_u` and spool
// speed `motor_omega` (+ = retraction, as in trajectory.csv). Observations
// (read by `fit`, ignored by `run`): everted length `length`, tip position
// `tip_x/y/z`. Recognised and ignored: `flow`, `reel_angle`. Pressures are
// gauge. Value type; every channel holds one value per row.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scenes/diagnostic.h"

namespace vine::scenes {

struct MeasuredChannel {
  std::string column;        // header name as written ("p_body_kpa")
  int col = 0;               // 1-based column of the header name
  std::vector<double> values;  // SI, one per row
};

struct MeasuredLog {
  std::string source;                // file path
  std::vector<double> t_s;           // row times [s], strictly increasing
  int header_line = 1;               // file line of the header row (1-based)
  std::vector<int> line;             // file line of each row (1-based)
  MeasuredChannel p_body_pa;         // body gauge pressure [Pa]
  std::array<std::optional<MeasuredChannel>, 3> p_act_pa;  // actuator gauge pressures [Pa]
  std::optional<MeasuredChannel> motor_u_v;           // motor voltage [V], + = retraction
  std::optional<MeasuredChannel> spool_omega_radps;   // spool speed [rad/s], + = retraction
  std::optional<MeasuredChannel> length_m;            // observed everted length [m]
  std::array<std::optional<MeasuredChannel>, 3> tip_m;  // observed tip x, y, z [m]
};

// Parses the text of a log; `name` is used in marks.
LoadResult<MeasuredLog> parseMeasuredLog(const std::string& name, const std::string& text);
// Reads and parses a file.
LoadResult<MeasuredLog> loadMeasuredLog(const std::string& path);

// Linear interpolation of a channel at time t [s] on the log's own
// timestamps (so uneven sampling, a rig's jitter, is followed as logged);
// before the first row the first value holds, after the last the last.
double valueAt(const MeasuredLog& log, const MeasuredChannel& channel, double t_s);

}  // namespace vine::scenes
