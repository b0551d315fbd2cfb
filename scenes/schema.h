// schema: typed, unit-aware reading of a Document map into SI values, with
// every problem recorded as a diagnostic at the offending node.
//
// Internal to scenes/ (the compilers of scene, robot, teleop, case and sweep
// files use it). A MapReader remembers which keys were read; finish()
// reports every other key as unknown, with a "did you mean" hint. Keys of a
// physical quantity carry their unit as a suffix (radius_m, radius_cm,
// radius_mm); the reader accepts any suffix of the quantity's dimension,
// returns SI, and refuses the same quantity given twice in two units.
#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scenes/diagnostic.h"
#include "scenes/document.h"

namespace vine::scenes {

struct UnitSuffix {
  std::string_view suffix;  // without the underscore: "cm"
  double to_si;             // SI value of 1 file unit
};

// A physical dimension: its accepted suffixes, the first one SI.
struct Dimension {
  std::string_view si_name;  // for messages: "m"
  std::vector<UnitSuffix> suffixes;
};

namespace dim {
const Dimension& length();        // m, cm, mm
const Dimension& angle();         // rad, deg
const Dimension& pressure();      // pa, kpa, mpa, gpa, psi
const Dimension& time();          // s, ms
const Dimension& mass();          // kg, g
const Dimension& speed();         // mps
const Dimension& acceleration();  // mps2
const Dimension& frequency();     // hz
}  // namespace dim

// Closed interval by default; SI bounds.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range fraction() { return {0.0, 1.0, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const;
};

enum class Need { Optional, Required };

// Parses a plain YAML scalar as a finite number (decimal or exponent form).
std::optional<double> parseNumber(std::string_view text);

class MapReader {
 public:
  // `what` names the map in messages ("obstacle 'aperture'"). A node that is
  // not a map is reported once and every later read returns nothing.
  MapReader(const Node& node, Diagnostics& diags, std::string what);

  bool valid() const { return map_ != nullptr; }
  const SourceMark& mark() const;
  const std::string& what() const { return what_; }
  Diagnostics& diags() { return diags_; }

  // Raw access; marks the key as known.
  const Node* node(std::string_view key, Need need = Need::Optional);
  bool has(std::string_view key) const;
  // The key under which a quantity is written (first unit variant present),
  // or base + SI suffix when absent: for placing messages.
  std::string keyOf(std::string_view base, const Dimension& d) const;
  // True if any unit variant of the quantity is present.
  bool hasQuantity(std::string_view base, const Dimension& d) const;
  // Marks a key as known without reading it (a key read by another pass).
  void allow(std::string_view key);

  std::optional<std::string> string(std::string_view key, Need need = Need::Optional);
  std::optional<bool> boolean(std::string_view key, Need need = Need::Optional);
  std::optional<long> integer(std::string_view key, Need need, long lo, long hi);
  std::optional<double> number(std::string_view key, Need need = Need::Optional,
                               Range range = Range::any());
  // `base` without suffix; result in SI.
  std::optional<double> quantity(std::string_view base, const Dimension& d,
                                 Need need = Need::Optional, Range range = Range::any());
  // Three numbers; `d` null for a dimensionless vector.
  std::optional<Eigen::Vector3d> vector3(std::string_view base, const Dimension* d,
                                         Need need = Need::Optional);
  // Fixed-length number list (e.g. a quaternion).
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t count,
                                             Need need = Need::Optional);

  template <class E>
  std::optional<E> choice(std::string_view key, std::initializer_list<std::pair<std::string_view, E>> options,
                          Need need = Need::Optional) {
    std::optional<std::string> s = string(key, need);
    if (!s) return std::nullopt;
    std::string names;
    for (const auto& [name, value] : options) {
      if (name == *s) return value;
      names += names.empty() ? "" : ", ";
      names += name;
    }
    error(key, what_ + ": '" + std::string(key) + "' must be one of " + names + ", got '" + *s + "'");
    return std::nullopt;
  }

  // Report at a key's value (or at the map when the key is absent).
  void error(std::string_view key, std::string message);
  SourceMark markOf(std::string_view key) const;

  // Reports every key not read or allowed. Call once, after all reads.
  void finish();

 private:
  std::optional<std::pair<std::string, const Node*>> findQuantity(std::string_view base,
                                                                  const Dimension& d, double* to_si);
  void missing(std::string_view key);

  const Node* map_ = nullptr;
  SourceMark fallback_;
  Diagnostics& diags_;
  std::string what_;
  std::vector<std::string> known_;
};

// Scalar-node helpers for sequence items.
std::optional<double> readNumber(const Node& n, Diagnostics& diags, const std::string& what);
std::optional<std::string> readString(const Node& n, Diagnostics& diags, const std::string& what);

// Formats a number the short way for messages (%.6g).
std::string num(double v);

}  // namespace vine::scenes
