#include "scenes/teleop_loader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "controller/joystick.h"
#include "scenes/csv_rows.h"
#include "scenes/schema.h"
#include "scenes/text_file.h"
#include "scenes/yaml_document.h"

namespace vine::scenes {

namespace {

// Unit quaternions from files may carry rounding; beyond this they are typos.
constexpr double kQuaternionNormTolerance = 1e-3;

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::optional<Keyframe> compileKeyframe(const Node& n, std::size_t index, Diagnostics& diags) {
  MapReader r(n, diags, "keyframe " + std::to_string(index + 1));
  if (!r.valid()) return std::nullopt;
  Keyframe k;
  const std::size_t before = diags.size();
  k.t_s = r.quantity("t", dim::time(), Need::Required, Range::nonNegative()).value_or(0.0);
  k.name = r.string("name").value_or("");
  k.pressure_knob = r.number("pressure", Need::Optional, Range::fraction());
  k.speed_slider = r.number("speed", Need::Optional, Range::fraction());
  k.direction = r.choice<Direction>("direction", {{"grow", Direction::Grow}, {"retract", Direction::Retract}});
  k.estop = r.boolean("estop");
  if (static_cast<int>(r.has("bend")) + static_cast<int>(r.has("quaternion")) + static_cast<int>(r.has("aim")) > 1) {
    r.error(r.has("aim") ? "aim" : "quaternion",
            r.what() + ": give the joystick as one of 'bend', 'quaternion' or 'aim'");
  }
  if (const Node* aim = r.node("aim")) {
    MapReader a(*aim, diags, r.what() + " aim");
    const Dimension length = dim::length();
    const std::optional<Eigen::Vector3d> p = a.vector3("point", &length, Need::Required);
    const std::optional<double> gain = a.number("gain", Need::Optional, Range::positive());
    const std::optional<double> max_bend =
        a.quantity("max_bend", dim::angle(), Need::Required, Range::closed(0.0, std::numbers::pi));
    a.finish();
    if (max_bend && *max_bend <= 0.0) {
      diags.error(aim->mark, r.what() + " aim: 'max_bend' must be > 0");
    } else if (p && max_bend) {
      k.aim = Aim{*p, gain.value_or(1.0), *max_bend};
    }
  }
  if (const Node* bend = r.node("bend")) {
    MapReader b(*bend, diags, r.what() + " bend");
    const std::optional<double> angle =
        b.quantity("angle", dim::angle(), Need::Required, Range::closed(0.0, std::numbers::pi));
    const std::optional<double> plane = b.quantity("plane", dim::angle(), Need::Required);
    b.finish();
    if (angle && plane) k.joystick = controller::bendQuaternion(*angle, *plane);
  }
  if (const std::optional<std::vector<double>> q = r.numbers("quaternion", 4)) {
    const double norm = std::sqrt((*q)[0] * (*q)[0] + (*q)[1] * (*q)[1] + (*q)[2] * (*q)[2] + (*q)[3] * (*q)[3]);
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      r.error("quaternion", r.what() + ": 'quaternion' [w, x, y, z] must have unit norm, got " + num(norm));
    } else {
      k.joystick = controller::Quaternion{(*q)[0] / norm, (*q)[1] / norm, (*q)[2] / norm, (*q)[3] / norm};
    }
  }
  r.finish();
  if (diags.size() != before) return std::nullopt;
  return k;
}

}  // namespace

std::optional<TeleopScript> compileTeleopScript(const Node& root, Diagnostics& diags) {
  MapReader r(root, diags, "teleop script");
  if (!r.valid()) return std::nullopt;
  const std::size_t before = diags.size();
  TeleopScript s;
  r.string("kind");  // checked by the caller
  s.name = r.string("name").value_or("");
  s.interpolation = r.choice<Interpolation>("interpolation", {{"hold", Interpolation::Hold},
                                                              {"linear", Interpolation::Linear}},
                                            Need::Required)
                        .value_or(Interpolation::Hold);
  const Node* list = r.node("keyframes", Need::Required);
  r.finish();
  if (list == nullptr) return std::nullopt;
  if (!list->isSequence() || list->items.empty()) {
    diags.error(list->mark, "teleop script: 'keyframes' must be a non-empty list");
    return std::nullopt;
  }
  for (std::size_t i = 0; i < list->items.size(); ++i) {
    std::optional<Keyframe> k = compileKeyframe(list->items[i], i, diags);
    if (!k) continue;
    const SourceMark& at = list->items[i].mark;
    if (i == 0) {
      if (k->t_s != 0.0) diags.error(at, "teleop script: the first keyframe must be at t_s: 0");
      if (!k->pressure_knob || !k->speed_slider || !k->direction || !(k->joystick || k->aim) || !k->estop) {
        diags.error(at, "teleop script: the first keyframe must set pressure, speed, direction, "
                        "bend (or quaternion or aim) and estop");
      }
    } else if (!s.keyframes.empty() && !(k->t_s > s.keyframes.back().t_s)) {
      diags.error(at, "keyframe " + std::to_string(i + 1) + ": t_s " + num(k->t_s) +
                          " must be later than the previous keyframe's " + num(s.keyframes.back().t_s));
    }
    if (!k->name.empty() && std::any_of(s.keyframes.begin(), s.keyframes.end(),
                                        [&](const Keyframe& e) { return e.name == k->name; })) {
      diags.error(at, "keyframe " + std::to_string(i + 1) + ": name '" + k->name + "' is used twice");
    }
    s.keyframes.push_back(*k);
  }
  if (diags.size() != before) return std::nullopt;
  return s;
}

// The log is nine numeric columns with a header. A hand parser is used
// because it has to report line:col for every bad field and to read doubles
// exactly (std::from_chars round-trips %.17g); no CSV package in Debian
// gives field positions, and the format has no quoting to handle.
LoadResult<RecordedLog> parseRecordedLog(const std::string& name, const std::string& text) {
  std::vector<Diagnostic> problems = checkText(name, text);
  if (!problems.empty()) return LoadResult<RecordedLog>::failure(std::move(problems));
  static const std::array<const char*, 9> kColumns{"t_s", "r_p", "r_m", "d", "q_w", "q_x", "q_y", "q_z", "estop"};
  constexpr std::size_t kMaxErrors = 20;
  Diagnostics diags;
  RecordedLog log;
  std::array<int, 9> column_of{};  // field index of each SPEC column
  bool have_header = false;
  std::size_t field_count = 0;
  int line_no = 0;
  forEachCsvRow(text, [&](int row_line, const std::vector<CsvField>& fields) {
    line_no = row_line;
    if (!have_header) {
      have_header = true;
      field_count = fields.size();
      column_of.fill(-1);
      for (std::size_t i = 0; i < fields.size(); ++i) {
        bool known = false;
        for (std::size_t c = 0; c < kColumns.size(); ++c) {
          if (fields[i].text != kColumns[c]) continue;
          known = true;
          if (column_of[c] >= 0) {
            diags.error({name, line_no, fields[i].col}, "duplicate column '" + std::string(fields[i].text) + "'");
          }
          column_of[c] = static_cast<int>(i);
        }
        if (!known) {
          diags.error({name, line_no, fields[i].col},
                      "unknown column '" + std::string(fields[i].text) +
                          "' (a log has t_s, r_p, r_m, d, q_w, q_x, q_y, q_z, estop)");
        }
      }
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        if (column_of[c] < 0) diags.error({name, line_no, 1}, std::string("missing column '") + kColumns[c] + "'");
      }
      return diags.empty();
    }

    if (fields.size() != field_count) {
      diags.error({name, line_no, 1}, "row has " + std::to_string(fields.size()) + " fields, the header " +
                                          std::to_string(field_count));
      return diags.size() < kMaxErrors;
    }
    const std::size_t before = diags.size();
    const auto field = [&](std::size_t c) {
      const CsvField& f = fields[static_cast<std::size_t>(column_of[c])];
      return std::pair<std::string_view, int>(f.text, f.col);
    };
    const auto number = [&](std::size_t c) {
      const auto [f, col] = field(c);
      const std::optional<double> v = parseNumber(f);
      if (!v) diags.error({name, line_no, col}, std::string(kColumns[c]) + ": expected a number, got '" + std::string(f) + "'");
      return v.value_or(0.0);
    };
    const auto integer = [&](std::size_t c, int lo, int hi) {
      const auto [f, col] = field(c);
      std::string_view t = f;
      if (!t.empty() && t.front() == '+') t.remove_prefix(1);
      int v = 0;
      const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
      if (t.empty() || ec != std::errc() || p != t.data() + t.size()) {
        diags.error({name, line_no, col}, std::string(kColumns[c]) + ": expected an integer, got '" + std::string(f) + "'");
      } else if (v < lo || v > hi) {
        diags.error({name, line_no, col}, std::string(kColumns[c]) + ": must be in [" + std::to_string(lo) + ", " +
                                              std::to_string(hi) + "], got " + std::to_string(v));
      }
      return v;
    };
    LogSample s;
    s.t_s = number(0);
    s.r_p = integer(1, 0, 1023);
    s.r_m = integer(2, 0, 1023);
    s.d = integer(3, -1, 1);
    if (s.d == 0 && diags.size() == before) {
      diags.error({name, line_no, field(3).second}, "d: must be -1 (growth) or +1 (retraction), got 0");
    }
    s.q_w = number(4);
    s.q_x = number(5);
    s.q_y = number(6);
    s.q_z = number(7);
    s.estop = integer(8, 0, 1) != 0;
    if (diags.size() != before) return diags.size() < kMaxErrors;
    if (s.t_s < 0.0) diags.error({name, line_no, field(0).second}, "t_s: must be >= 0, got " + num(s.t_s));
    if (!log.samples.empty() && !(s.t_s > log.samples.back().t_s)) {
      diags.error({name, line_no, field(0).second}, "t_s: " + num(s.t_s) + " must be later than the previous row's " +
                                                        num(log.samples.back().t_s));
    }
    const double norm = std::sqrt(s.q_w * s.q_w + s.q_x * s.q_x + s.q_y * s.q_y + s.q_z * s.q_z);
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      diags.error({name, line_no, field(4).second}, "q_w..q_z: quaternion norm must be 1, got " + num(norm));
    }
    log.samples.push_back(s);
    return diags.size() < kMaxErrors;
  });
  if (!have_header && diags.empty()) diags.error({name, 1, 1}, "log has no header row");
  if (have_header && log.samples.empty() && diags.empty()) diags.error({name, line_no, 1}, "log has no data rows");
  if (!diags.empty()) return LoadResult<RecordedLog>::failure(diags.take());
  return LoadResult<RecordedLog>::success(std::move(log));
}

std::string formatRecordedLog(const RecordedLog& log) {
  std::string out = "t_s,r_p,r_m,d,q_w,q_x,q_y,q_z,estop\n";
  char buf[256];
  for (const LogSample& s : log.samples) {
    std::snprintf(buf, sizeof buf, "%.17g,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%d\n", s.t_s, s.r_p, s.r_m, s.d, s.q_w,
                  s.q_x, s.q_y, s.q_z, s.estop ? 1 : 0);
    out += buf;
  }
  return out;
}

TeleopFormat detectTeleopFormat(const std::string& path, const std::string& text) {
  const std::string ext = lowerExtension(path);
  if (ext == ".csv") return TeleopFormat::Log;
  if (ext == ".yaml" || ext == ".yml") return TeleopFormat::Script;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string_view::npos && line[first] != '#') {
      return line.substr(first).rfind("t_s", 0) == 0 ? TeleopFormat::Log : TeleopFormat::Script;
    }
    pos = end + 1;
  }
  return TeleopFormat::Script;
}

LoadResult<Teleop> loadTeleop(const std::string& path, const std::vector<Override>& overrides) {
  LoadResult<std::string> text = readTextFile(path);
  if (!text.ok()) return LoadResult<Teleop>::failure(std::move(text.diagnostics));
  Teleop t;
  t.source_path = path;
  if (detectTeleopFormat(path, *text.value) == TeleopFormat::Log) {
    if (!overrides.empty()) {
      const SourceMark& at = overrides.front().origin;
      return LoadResult<Teleop>::failure(
          {Diagnostic{at.file, at.line, at.col, "'" + overrides.front().path + "': a recorded log (" + path +
                                                    ") has no settable values"}});
    }
    LoadResult<RecordedLog> log = parseRecordedLog(path, *text.value);
    if (!log.ok()) return LoadResult<Teleop>::failure(std::move(log.diagnostics));
    t.input = std::move(*log.value);
    return LoadResult<Teleop>::success(std::move(t));
  }
  LoadResult<Node> doc = parseYamlText(path, *text.value);
  if (!doc.ok()) return LoadResult<Teleop>::failure(std::move(doc.diagnostics));
  Diagnostics diags;
  const Node* kind = doc.value->find("kind");
  if (kind != nullptr && !(kind->isScalar() && kind->text == "teleop")) {
    diags.error(kind->mark, "expected a teleop script (kind: teleop), got kind '" + kind->text + "'");
    return LoadResult<Teleop>::failure(diags.take());
  }
  for (const Override& o : overrides) applyOverride(*doc.value, o, diags);
  std::optional<TeleopScript> script = diags.empty() ? compileTeleopScript(*doc.value, diags) : std::nullopt;
  if (!diags.empty() || !script) return LoadResult<Teleop>::failure(diags.take());
  t.input = std::move(*script);
  return LoadResult<Teleop>::success(std::move(t));
}

}  // namespace vine::scenes
