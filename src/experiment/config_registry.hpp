// The config key registry: every user-settable key as one table entry (its Config field, range
// or choices, unit and meaning), and how a key's value and range print. Used by config.cpp
// (parsing, checks, YAML output); not part of the public config interface.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "experiment/config.hpp"

namespace armswing::experiment::config_registry {

// Unbounded end of a numeric range.
constexpr double kInf = std::numeric_limits<double>::infinity();

// A key's value in typed form (doubles, ints, or a choice name).
using Value = std::variant<double, int, std::string>;

// What a key holds.
enum class Kind { Double, Int, Choice };

// Allowed numeric interval; infinite ends mean unbounded.
struct Bounds {
  // Lower end.
  double lo = -kInf;
  // Upper end.
  double hi = kInf;
  // True when lo itself is not allowed.
  bool lo_open = false;
  // True when hi itself is not allowed.
  bool hi_open = false;
  // True when any negative value is also allowed (means "off").
  bool negative_ok = false;
};

// Reads and writes one Config field.
struct Access {
  // Kind of the field.
  Kind kind;
  // Reads the field.
  Value (*get)(const Config&);
  // Writes the field (value already validated).
  void (*set)(Config&, const Value&);
};

// One registry entry: everything about one user-settable key.
struct Key {
  // Dotted name, "group.leaf".
  const char* name;
  // How to read/write the Config field (and its kind).
  Access access;
  // Allowed range (Double, Int).
  Bounds bounds;
  // Allowed values (Choice), case-sensitive.
  std::vector<std::string> choices;
  // SI unit, "" if dimensionless.
  const char* unit;
  // One-line meaning.
  const char* meaning;
};

// The registry: every key, grouped by its first component, in output order.
const std::vector<Key>& registry();

// The registry entry named `name`, or nullptr.
const Key* findKey(std::string_view name);

// True when `name` is the group part of some key ("gait").
bool isGroup(std::string_view name);

// "group" of "group.leaf".
std::string groupOf(std::string_view name);

// "leaf" of "group.leaf".
std::string leafOf(std::string_view name);

// Shortest text that reads back to exactly `d`; plain decimals unless they get long.
std::string formatDouble(double d);

// A Value as text (as written to YAML and shown in messages).
std::string formatValue(const Value& v);

// What a key allows, e.g. "integer 2..200", "[0, 1] m", "one of free, zero, limit".
std::string allowedText(const Key& k);

// Short form of allowedText for the help table ("free|zero|limit", "2..200").
std::string helpRangeText(const Key& k);

// "double" / "int" / "choice".
const char* kindName(Kind kind);

}  // namespace armswing::experiment::config_registry
