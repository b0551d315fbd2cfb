#include "scenes/measured_log.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/csv_rows.h"
#include "scenes/schema.h"
#include "scenes/text_file.h"

namespace vine::scenes {

namespace {

constexpr std::size_t kMaxErrors = 20;

const Dimension& voltage() {
  static const Dimension d{"V", {{"v", 1.0}, {"mv", 1e-3}}};
  return d;
}
const Dimension& angularSpeed() {
  static const Dimension d{"rad/s", {{"radps", 1.0}, {"rpm", 2.0 * std::numbers::pi / 60.0},
                                      {"degps", std::numbers::pi / 180.0}}};
  return d;
}
// Flow is recognised so that a rig's log can be given as recorded; nothing
// reads it, so only its unit's name matters.
const Dimension& flow() {
  static const Dimension d{"kg/s", {{"kgps", 1.0}, {"gps", 1e-3}, {"slpm", 1.0}, {"lpm", 1.0}, {"m3ps", 1.0}}};
  return d;
}

enum class Role { Time, Body, Act1, Act2, Act3, MotorU, MotorOmega, Length, TipX, TipY, TipZ, Ignored };

struct ColumnSpec {
  std::string_view base;
  const Dimension& (*dimension)();
  Role role;
};

const std::array<ColumnSpec, 13>& columnSpecs() {
  static const std::array<ColumnSpec, 13> specs{{
      {"t", &dim::time, Role::Time},
      {"p_body", &dim::pressure, Role::Body},
      {"p_act1", &dim::pressure, Role::Act1},
      {"p_act2", &dim::pressure, Role::Act2},
      {"p_act3", &dim::pressure, Role::Act3},
      {"motor_u", &voltage, Role::MotorU},
      {"motor_omega", &angularSpeed, Role::MotorOmega},
      {"length", &dim::length, Role::Length},
      {"tip_x", &dim::length, Role::TipX},
      {"tip_y", &dim::length, Role::TipY},
      {"tip_z", &dim::length, Role::TipZ},
      {"flow", &flow, Role::Ignored},
      {"reel_angle", &dim::angle, Role::Ignored},
  }};
  return specs;
}

std::string unitList(const Dimension& d) {
  std::string s;
  for (const UnitSuffix& u : d.suffixes) s += (s.empty() ? "_" : ", _") + std::string(u.suffix);
  return s;
}

std::string knownColumns() {
  std::string s;
  for (const ColumnSpec& c : columnSpecs()) s += (s.empty() ? "" : ", ") + std::string(c.base) + "_<unit>";
  return s;
}

// One header field resolved: which quantity and the factor to SI.
struct Resolved {
  const ColumnSpec* spec = nullptr;
  double to_si = 1.0;
};

std::optional<Resolved> resolveColumn(const CsvField& f, const std::string& name, int line, Diagnostics& diags) {
  const SourceMark at{name, line, f.col};
  for (const ColumnSpec& c : columnSpecs()) {
    const Dimension& d = c.dimension();
    if (f.text == c.base) {
      diags.error(at, "column '" + std::string(f.text) + "' has no unit: write it with a suffix (" + unitList(d) + ")");
      return std::nullopt;
    }
    if (f.text.size() <= c.base.size() + 1 || f.text.substr(0, c.base.size()) != c.base ||
        f.text[c.base.size()] != '_') {
      continue;
    }
    const std::string_view suffix = f.text.substr(c.base.size() + 1);
    for (const UnitSuffix& u : d.suffixes) {
      if (u.suffix == suffix) return Resolved{&c, u.to_si};
    }
    // "p_act1" is not a prefix of another base, but "t" is of "t_..." only: a bad unit, not an unknown name.
    diags.error(at, "column '" + std::string(f.text) + "': '" + std::string(suffix) + "' is not a unit of " +
                        std::string(c.base) + " (" + std::string(d.si_name) + "): use " + unitList(d));
    return std::nullopt;
  }
  diags.error(at, "unknown column '" + std::string(f.text) + "' (a measured-input log has " + knownColumns() + ")");
  return std::nullopt;
}

std::optional<MeasuredChannel>* slotOf(MeasuredLog& log, Role role, std::optional<MeasuredChannel>& time,
                                       std::optional<MeasuredChannel>& body) {
  switch (role) {
    case Role::Time: return &time;
    case Role::Body: return &body;
    case Role::Act1: return &log.p_act_pa[0];
    case Role::Act2: return &log.p_act_pa[1];
    case Role::Act3: return &log.p_act_pa[2];
    case Role::MotorU: return &log.motor_u_v;
    case Role::MotorOmega: return &log.spool_omega_radps;
    case Role::Length: return &log.length_m;
    case Role::TipX: return &log.tip_m[0];
    case Role::TipY: return &log.tip_m[1];
    case Role::TipZ: return &log.tip_m[2];
    case Role::Ignored: return nullptr;
  }
  return nullptr;
}

}  // namespace

// The fields are read by hand for the reasons of parseRecordedLog
// (teleop_loader.cpp): every bad cell is reported at its line:col.
LoadResult<MeasuredLog> parseMeasuredLog(const std::string& name, const std::string& text) {
  std::vector<Diagnostic> problems = checkText(name, text);
  if (!problems.empty()) return LoadResult<MeasuredLog>::failure(std::move(problems));
  Diagnostics diags;
  MeasuredLog log;
  log.source = name;
  std::optional<MeasuredChannel> time;
  std::optional<MeasuredChannel> body;
  // Per header field: the channel it fills (null: ignored) and its factor to SI.
  std::vector<std::pair<std::optional<MeasuredChannel>*, double>> targets;
  std::size_t t_index = 0;  // header field of the time column
  bool have_header = false;
  int last_line = 0;
  forEachCsvRow(text, [&](int line, const std::vector<CsvField>& fields) {
    last_line = line;
    if (!have_header) {
      have_header = true;
      log.header_line = line;
      std::vector<std::string_view> seen;
      for (const CsvField& f : fields) {
        const std::optional<Resolved> r = resolveColumn(f, name, line, diags);
        if (!r) {
          targets.emplace_back(nullptr, 1.0);
          continue;
        }
        if (std::find(seen.begin(), seen.end(), r->spec->base) != seen.end()) {
          diags.error({name, line, f.col}, "column '" + std::string(f.text) + "': " + std::string(r->spec->base) +
                                               " is given twice");
        }
        seen.push_back(r->spec->base);
        std::optional<MeasuredChannel>* slot = slotOf(log, r->spec->role, time, body);
        if (r->spec->role == Role::Time) t_index = targets.size();
        if (slot != nullptr && !slot->has_value()) *slot = MeasuredChannel{std::string(f.text), f.col, {}};
        targets.emplace_back(slot, r->to_si);
      }
      if (!time) diags.error({name, line, 1}, "missing column t_<time> (t_s or t_ms): the time of each row");
      if (!body) diags.error({name, line, 1}, "missing column p_body_<pressure> (e.g. p_body_kpa): the body pressure");
      if (log.motor_u_v && log.spool_omega_radps) {
        diags.error({name, line, log.spool_omega_radps->col},
                    "give the motor voltage (" + log.motor_u_v->column + ") or the spool speed (" +
                        log.spool_omega_radps->column + "), not both");
      }
      return diags.empty();
    }
    if (fields.size() != targets.size()) {
      diags.error({name, line, 1}, "row has " + std::to_string(fields.size()) + " fields, the header " +
                                       std::to_string(targets.size()));
      return diags.size() < kMaxErrors;
    }
    const std::size_t before = diags.size();
    std::vector<double> row(fields.size(), 0.0);
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const CsvField& f = fields[i];
      if (f.text.empty()) {
        diags.error({name, line, f.col}, "empty cell (every row gives every column)");
        continue;
      }
      const std::optional<double> v = parseNumber(f.text);
      if (!v) {
        diags.error({name, line, f.col}, "expected a finite number, got '" + std::string(f.text) + "'");
        continue;
      }
      row[i] = *v * targets[i].second;
      if (!std::isfinite(row[i])) diags.error({name, line, f.col}, "'" + std::string(f.text) + "' overflows in SI units");
    }
    if (diags.size() != before) return diags.size() < kMaxErrors;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (targets[i].first != nullptr) (*targets[i].first)->values.push_back(row[i]);
    }
    const std::vector<double>& t = time->values;
    const int t_col = fields[t_index].col;
    if (t.back() < 0.0) diags.error({name, line, t_col}, "time " + num(t.back()) + " s must be >= 0");
    if (t.size() >= 2 && !(t.back() > t[t.size() - 2])) {
      diags.error({name, line, t_col}, "time " + num(t.back()) + " s must be later than the previous row's " +
                                           num(t[t.size() - 2]) + " s");
    }
    log.line.push_back(line);
    return diags.size() < kMaxErrors;
  });
  if (!have_header && diags.empty()) diags.error({name, 1, 1}, "log has no header row");
  if (have_header && diags.empty() && log.line.empty()) diags.error({name, last_line, 1}, "log has no data rows");
  if (!diags.empty()) return LoadResult<MeasuredLog>::failure(diags.take());
  log.t_s = std::move(time->values);
  log.p_body_pa = std::move(*body);
  return LoadResult<MeasuredLog>::success(std::move(log));
}

LoadResult<MeasuredLog> loadMeasuredLog(const std::string& path) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<MeasuredLog>::failure(std::move(text.diagnostics));
  return parseMeasuredLog(path, *text.value);
}

double valueAt(const MeasuredLog& log, const MeasuredChannel& channel, double t_s) {
  const std::vector<double>& t = log.t_s;
  const std::vector<double>& v = channel.values;
  if (t_s <= t.front()) return v.front();
  if (t_s >= t.back()) return v.back();
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin());
  const std::size_t lo = hi - 1;
  const double w = (t_s - t[lo]) / (t[hi] - t[lo]);
  return (1.0 - w) * v[lo] + w * v[hi];  // no overflow of v[hi] - v[lo] for values near the double range
}

}  // namespace vine::scenes
