#include "scenes/schema.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace vine::scenes {

namespace dim {
const Dimension& length() {
  static const Dimension d{"m", {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}}};
  return d;
}
const Dimension& angle() {
  static const Dimension d{"rad", {{"rad", 1.0}, {"deg", std::numbers::pi / 180.0}}};
  return d;
}
const Dimension& pressure() {
  static const Dimension d{"Pa", {{"pa", 1.0}, {"kpa", 1000.0}, {"mpa", 1e6}, {"gpa", 1e9}, {"psi", 6894.757293168361}}};
  return d;
}
const Dimension& time() {
  static const Dimension d{"s", {{"s", 1.0}, {"ms", 0.001}}};
  return d;
}
const Dimension& mass() {
  static const Dimension d{"kg", {{"kg", 1.0}, {"g", 0.001}}};
  return d;
}
const Dimension& speed() {
  static const Dimension d{"m/s", {{"mps", 1.0}}};
  return d;
}
const Dimension& acceleration() {
  static const Dimension d{"m/s^2", {{"mps2", 1.0}}};
  return d;
}
const Dimension& frequency() {
  static const Dimension d{"Hz", {{"hz", 1.0}}};
  return d;
}
}  // namespace dim

bool Range::contains(double v) const {
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::optional<double> parseNumber(std::string_view text) {
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

namespace {

std::string describeRange(const Range& r, double scale, std::string_view unit) {
  const bool lo = std::isfinite(r.min);
  const bool hi = std::isfinite(r.max);
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  if (lo && hi) {
    return std::string("in ") + (r.min_open ? "(" : "[") + num(r.min / scale) + ", " +
           num(r.max / scale) + (r.max_open ? ")" : "]") + u;
  }
  if (lo) return std::string(r.min_open ? "> " : ">= ") + num(r.min / scale) + u;
  if (hi) return std::string(r.max_open ? "< " : "<= ") + num(r.max / scale) + u;
  return "finite";
}

// Levenshtein distance, for "did you mean" hints on unknown keys.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// "'abc'", "a quoted '0.5'" or "a mapping": what stood where a number should.
std::string describeNonNumber(const Node& n) {
  if (!n.isScalar()) return std::string("a ") + kindName(n.kind);
  return (n.quoted ? "a quoted '" : "'") + n.text + "'";
}

}  // namespace

MapReader::MapReader(const Node& node, Diagnostics& diags, std::string what)
    : fallback_(node.mark), diags_(diags), what_(std::move(what)) {
  if (node.isMap()) {
    map_ = &node;
  } else {
    diags_.error(node.mark, what_ + " must be a mapping, got a " + kindName(node.kind));
  }
}

const SourceMark& MapReader::mark() const { return fallback_; }

bool MapReader::has(std::string_view key) const { return map_ != nullptr && map_->find(key) != nullptr; }

bool MapReader::hasQuantity(std::string_view base, const Dimension& d) const {
  for (const UnitSuffix& u : d.suffixes) {
    if (has(std::string(base) + "_" + std::string(u.suffix))) return true;
  }
  return false;
}

std::string MapReader::keyOf(std::string_view base, const Dimension& d) const {
  for (const UnitSuffix& u : d.suffixes) {
    std::string key = std::string(base) + "_" + std::string(u.suffix);
    if (has(key)) return key;
  }
  return std::string(base) + "_" + std::string(d.suffixes.front().suffix);
}

void MapReader::allow(std::string_view key) { known_.emplace_back(key); }

SourceMark MapReader::markOf(std::string_view key) const {
  if (map_ != nullptr) {
    if (const Node* n = map_->find(key)) return n->mark;
  }
  return fallback_;
}

void MapReader::error(std::string_view key, std::string message) {
  diags_.error(markOf(key), std::move(message));
}

void MapReader::missing(std::string_view key) {
  diags_.error(fallback_, what_ + ": missing required key '" + std::string(key) + "'");
}

const Node* MapReader::node(std::string_view key, Need need) {
  known_.emplace_back(key);
  if (map_ == nullptr) return nullptr;
  const Node* n = map_->find(key);
  if (n == nullptr && need == Need::Required) missing(key);
  return n;
}

std::optional<std::string> MapReader::string(std::string_view key, Need need) {
  const Node* n = node(key, need);
  if (n == nullptr) return std::nullopt;
  if (!n->isScalar()) {
    error(key, what_ + ": '" + std::string(key) + "' must be a string, got a " + kindName(n->kind));
    return std::nullopt;
  }
  return n->text;
}

std::optional<bool> MapReader::boolean(std::string_view key, Need need) {
  const Node* n = node(key, need);
  if (n == nullptr) return std::nullopt;
  if (n->isScalar() && !n->quoted) {
    if (n->text == "true") return true;
    if (n->text == "false") return false;
  }
  error(key, what_ + ": '" + std::string(key) + "' must be true or false, got '" + n->text + "'");
  return std::nullopt;
}

std::optional<long> MapReader::integer(std::string_view key, Need need, long lo, long hi) {
  const Node* n = node(key, need);
  if (n == nullptr) return std::nullopt;
  long v = 0;
  const std::string& t = n->text;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (!n->isScalar() || n->quoted || ec != std::errc() || end != t.data() + t.size()) {
    error(key, what_ + ": '" + std::string(key) + "' must be an integer, got '" + t + "'");
    return std::nullopt;
  }
  if (v < lo || v > hi) {
    error(key, what_ + ": '" + std::string(key) + "' must be in [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "], got " + std::to_string(v));
    return std::nullopt;
  }
  return v;
}

std::optional<double> MapReader::number(std::string_view key, Need need, Range range) {
  const Node* n = node(key, need);
  if (n == nullptr) return std::nullopt;
  std::optional<double> v = n->isScalar() && !n->quoted ? parseNumber(n->text) : std::nullopt;
  if (!v) {
    error(key, what_ + ": '" + std::string(key) + "' must be a number, got " + describeNonNumber(*n));
    return std::nullopt;
  }
  if (!range.contains(*v)) {
    error(key, what_ + ": '" + std::string(key) + "' must be " + describeRange(range, 1.0, "") +
                   ", got " + num(*v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::pair<std::string, const Node*>> MapReader::findQuantity(std::string_view base,
                                                                          const Dimension& d,
                                                                          double* to_si) {
  std::optional<std::pair<std::string, const Node*>> found;
  for (const UnitSuffix& u : d.suffixes) {
    const std::string key = std::string(base) + "_" + std::string(u.suffix);
    known_.push_back(key);
    if (map_ == nullptr) continue;
    const Node* n = map_->find(key);
    if (n == nullptr) continue;
    if (found) {
      error(key, what_ + ": '" + std::string(base) + "' given twice ('" + found->first + "' and '" +
                     key + "'); keep one");
      continue;
    }
    found = std::make_pair(key, n);
    *to_si = u.to_si;
  }
  return found;
}

std::optional<double> MapReader::quantity(std::string_view base, const Dimension& d, Need need,
                                          Range range) {
  double to_si = 1.0;
  const auto found = findQuantity(base, d, &to_si);
  if (!found) {
    if (need == Need::Required && map_ != nullptr) {
      missing(std::string(base) + "_" + std::string(d.suffixes.front().suffix));
    }
    return std::nullopt;
  }
  const auto& [key, n] = *found;
  std::optional<double> v = n->isScalar() && !n->quoted ? parseNumber(n->text) : std::nullopt;
  if (!v) {
    error(key, what_ + ": '" + key + "' must be a number, got " + describeNonNumber(*n));
    return std::nullopt;
  }
  const double si = *v * to_si;
  if (!std::isfinite(si)) {
    error(key, what_ + ": '" + key + "' is " + num(*v) + ", too large to convert to " + std::string(d.si_name));
    return std::nullopt;
  }
  if (!range.contains(si)) {
    const std::string unit(key.substr(base.size() + 1));
    error(key, what_ + ": '" + key + "' must be " + describeRange(range, to_si, unit) + ", got " +
                   num(*v));
    return std::nullopt;
  }
  return si;
}

std::optional<std::vector<double>> MapReader::numbers(std::string_view key, std::size_t count,
                                                      Need need) {
  const Node* n = node(key, need);
  if (n == nullptr) return std::nullopt;
  if (!n->isSequence() || n->items.size() != count) {
    error(key, what_ + ": '" + std::string(key) + "' must be a list of " + std::to_string(count) +
                   " numbers");
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (const Node& item : n->items) {
    std::optional<double> v = readNumber(item, diags_, what_ + ": '" + std::string(key) + "'");
    ok = ok && v.has_value();
    out.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Eigen::Vector3d> MapReader::vector3(std::string_view base, const Dimension* d, Need need) {
  std::string key(base);
  double to_si = 1.0;
  if (d != nullptr) {
    const auto found = findQuantity(base, *d, &to_si);
    if (!found) {
      if (need == Need::Required && map_ != nullptr) {
        missing(std::string(base) + "_" + std::string(d->suffixes.front().suffix));
      }
      return std::nullopt;
    }
    key = found->first;
  }
  std::optional<std::vector<double>> v = numbers(key, 3, d != nullptr ? Need::Optional : need);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]) * to_si;
}

void MapReader::finish() {
  if (map_ == nullptr) return;
  for (const MapEntry& e : map_->entries) {
    if (std::find(known_.begin(), known_.end(), e.key) != known_.end()) continue;
    std::string hint;
    std::size_t best = 3;
    for (const std::string& k : known_) {
      const std::size_t dist = editDistance(e.key, k);
      if (dist < best) {
        best = dist;
        hint = " (did you mean '" + k + "'?)";
      }
    }
    diags_.error(e.key_mark, what_ + ": unknown key '" + e.key + "'" + hint);
  }
}

std::optional<double> readNumber(const Node& n, Diagnostics& diags, const std::string& what) {
  std::optional<double> v = n.isScalar() && !n.quoted ? parseNumber(n.text) : std::nullopt;
  if (!v) diags.error(n.mark, what + ": expected a number, got '" + n.text + "'");
  return v;
}

std::optional<std::string> readString(const Node& n, Diagnostics& diags, const std::string& what) {
  if (!n.isScalar()) {
    diags.error(n.mark, what + ": expected a string, got a " + kindName(n.kind));
    return std::nullopt;
  }
  return n.text;
}

}  // namespace vine::scenes
