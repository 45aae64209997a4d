// Run configuration: one key registry drives YAML loading, --set overrides, validation,
// YAML output and the --help table.
#include "experiment/config.hpp"

#include "gait/gait_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <variant>

namespace armswing::experiment {
namespace {

// Unbounded end of a numeric range.
constexpr double kInf = std::numeric_limits<double>::infinity();

// Leg length estimate from stature (hip to ankle), fraction of body.height.
constexpr double kLegPerHeight = 0.53;
// Longest step as a fraction of the leg length estimate.
constexpr double kStepPerLeg = 0.6;
// Narrowest step width, m.
constexpr double kMinStepWidth = 0.05;
// Widest step width as a fraction of body.height.
constexpr double kMaxWidthPerHeight = 0.35;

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

// [lo, hi].
Bounds closed(double lo, double hi) { return {lo, hi, false, false, false}; }
// (lo, hi].
Bounds openLow(double lo, double hi) { return {lo, hi, true, false, false}; }
// (lo, hi).
Bounds open(double lo, double hi) { return {lo, hi, true, true, false}; }
// Any finite number.
Bounds anyNumber() { return {}; }
// Negative (off) or (lo, hi].
Bounds negativeOrOpenLow(double lo, double hi) { return {lo, hi, true, false, true}; }

// Choice names of model::Sex, in enumerator order.
const std::vector<std::string>& choiceNames(model::Sex) {
  static const std::vector<std::string> names{"male", "female"};
  return names;
}

// Choice names of FootMomentMode, in enumerator order.
const std::vector<std::string>& choiceNames(FootMomentMode) {
  static const std::vector<std::string> names{"free", "zero", "limit"};
  return names;
}

// Field -> Value.
Value toValue(double d) { return d; }
// Field -> Value.
Value toValue(int i) { return i; }
// Field -> Value.
Value toValue(const std::string& s) { return s; }
// Field -> Value: the enumerator's choice name.
template <class E>
requires std::is_enum_v<E> Value toValue(E e) {
  return choiceNames(e).at(static_cast<std::size_t>(e));
}

// Value -> field.
void fromValue(const Value& v, double& f) { f = std::get<double>(v); }
// Value -> field.
void fromValue(const Value& v, int& f) { f = std::get<int>(v); }
// Value -> field.
void fromValue(const Value& v, std::string& f) { f = std::get<std::string>(v); }
// Value -> field: the enumerator named by the (validated) choice.
template <class E>
requires std::is_enum_v<E>
void fromValue(const Value& v, E& f) {
  const auto& names = choiceNames(E{});
  f = static_cast<E>(std::find(names.begin(), names.end(), std::get<std::string>(v)) -
                     names.begin());
}

// Kind of a Config field type.
template <class T>
constexpr Kind kindOf() {
  if constexpr (std::is_same_v<T, double>)
    return Kind::Double;
  else if constexpr (std::is_same_v<T, int>)
    return Kind::Int;
  else
    return Kind::Choice;
}

// Reads and writes one Config field.
struct Access {
  // Kind of the field.
  Kind kind;
  // Reads the field.
  Value (*get)(const Config&);
  // Writes the field (value already validated).
  void (*set)(Config&, const Value&);
};

// The accessor of Config field `config.*Group.*Field`.
template <auto Group, auto Field>
Access field() {
  using T = std::remove_cvref_t<decltype(std::declval<Config&>().*Group.*Field)>;
  return {kindOf<T>(), [](const Config& c) { return toValue((c.*Group).*Field); },
          [](Config& c, const Value& v) { fromValue(v, (c.*Group).*Field); }};
}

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
const std::vector<Key>& registry() {
  using model::BodyParams;
  using G = Config::Gait;
  using Gr = Config::Ground;
  using S = Config::Sim;
  using C = Config::Control;
  using P = Config::Perturb;
  // clang-format off
  static const std::vector<Key> keys = {
      {"body.height", field<&Config::body, &BodyParams::height_m>(),
       closed(1.0, 2.5), {}, "m", "standing height"},
      {"body.mass", field<&Config::body, &BodyParams::mass_kg>(),
       closed(20, 200), {}, "kg", "total body mass"},
      {"body.sex", field<&Config::body, &BodyParams::sex>(),
       {}, choiceNames(model::Sex{}), "", "de Leva table rows"},
      {"gait.type", field<&Config::gait, &G::type>(),
       {}, {"static", "dynamic"}, "", "static or dynamic walking"},
      {"gait.steps", field<&Config::gait, &G::steps>(),
       closed(2, 200), {}, "", "swing phases (last closes)"},
      {"gait.step_length", field<&Config::gait, &G::step_length>(),
       closed(0, 1.0), {}, "m", "forward advance per step"},
      {"gait.step_width", field<&Config::gait, &G::step_width>(),
       openLow(0, 0.6), {}, "m", "lateral sole centre distance"},
      {"gait.half_period", field<&Config::gait, &G::half_period>(),
       closed(0.2, 10), {}, "s", "double + single support"},
      {"gait.double_support_ratio", field<&Config::gait, &G::double_support_ratio>(),
       open(0, 1), {}, "", "double support / half period"},
      {"gait.swing_height", field<&Config::gait, &G::swing_height>(),
       closed(0, 0.3), {}, "m", "peak lift of the swing sole"},
      {"gait.stand_time", field<&Config::gait, &G::stand_time>(),
       closed(gait::GaitParams{}.preview_time, 30), {}, "s", "standing before step 1"},
      {"gait.rest_time", field<&Config::gait, &G::rest_time>(),
       closed(0, 30), {}, "s", "standing after last step"},
      {"gait.leg_extension", field<&Config::gait, &G::leg_extension>(),
       closed(0.7, 0.99), {}, "", "hip-ankle / leg length"},
      {"ground.friction", field<&Config::ground, &Gr::friction>(),
       openLow(0, 5), {}, "", "floor Coulomb friction"},
      {"ground.patch_friction", field<&Config::ground, &Gr::patch_friction>(),
       negativeOrOpenLow(0, 5), {}, "", "friction of a floor patch"},
      {"ground.patch_start", field<&Config::ground, &Gr::patch_start>(),
       anyNumber(), {}, "m", "x of the patch's near edge"},
      {"ground.patch_length", field<&Config::ground, &Gr::patch_length>(),
       closed(0, 100), {}, "m", "patch extent along x"},
      {"sim.timestep", field<&Config::sim, &S::timestep>(),
       closed(1e-4, 5e-3), {}, "s", "physics and control period"},
      {"perturb.force", field<&Config::perturb, &P::force>(),
       closed(0, 5000), {}, "N", "push magnitude (0: no push)"},
      {"perturb.direction", field<&Config::perturb, &P::direction>(),
       {}, {"forward", "back", "left", "right"}, "", "push direction, W +x -x +y -y"},
      {"perturb.time", field<&Config::perturb, &P::time>(),
       closed(0, 1000), {}, "s", "push start, simulation time"},
      {"perturb.duration", field<&Config::perturb, &P::duration>(),
       openLow(0, 10), {}, "s", "push length"},
      {"perturb.body", field<&Config::perturb, &P::body>(),
       {}, {"pelvis", "torso", "head"}, "", "body pushed, at its COM"},
      {"control.foot_moment", field<&Config::control, &C::foot_moment>(),
       {}, choiceNames(FootMomentMode{}), "", "stance foot vertical moment"},
      {"control.foot_moment_limit", field<&Config::control, &C::foot_moment_limit>(),
       closed(0, 1000), {}, "N*m", "|m_z| bound for `limit`"},
      {"control.task_kp", field<&Config::control, &C::task_kp>(),
       openLow(0, 1e5), {}, "1/s^2", "task stiffness"},
      {"control.task_kd", field<&Config::control, &C::task_kd>(),
       closed(0, 1e3), {}, "1/s", "task damping"},
      {"control.posture_kp", field<&Config::control, &C::posture_kp>(),
       closed(0, 1e4), {}, "1/s^2", "posture stiffness"},
      {"control.posture_kd", field<&Config::control, &C::posture_kd>(),
       closed(0, 1e3), {}, "1/s", "posture damping"},
  };
  // clang-format on
  return keys;
}

// Where each key's value came from ("file:line", "--set", ...), for error messages.
using Origins = std::map<std::string, std::string>;

// Shortest text that reads back to exactly `d`; plain decimals unless they get long.
std::string formatDouble(double d) {
  char buf[64];
  auto fixed = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::fixed);
  if (fixed.ec == std::errc{} && fixed.ptr - buf <= 12) return std::string(buf, fixed.ptr);
  auto shortest = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, shortest.ptr);
}

// A Value as text (as written to YAML and shown in messages).
std::string formatValue(const Value& v) {
  if (const double* d = std::get_if<double>(&v)) return formatDouble(*d);
  if (const int* i = std::get_if<int>(&v)) return std::to_string(*i);
  return std::get<std::string>(v);
}

// "group" of "group.leaf".
std::string groupOf(std::string_view name) { return std::string(name.substr(0, name.find('.'))); }

// "leaf" of "group.leaf".
std::string leafOf(std::string_view name) { return std::string(name.substr(name.find('.') + 1)); }

// What a key allows, e.g. "integer 2..200", "[0, 1] m", "one of: free, zero, limit".
std::string allowedText(const Key& k) {
  const std::string unit = *k.unit ? std::string(" ") + k.unit : "";
  const Bounds& b = k.bounds;
  switch (k.access.kind) {
    case Kind::Choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? ", " : "") + k.choices[i];
      return s;
    }
    case Kind::Int:
      return "integer " + formatDouble(b.lo) + ".." + formatDouble(b.hi);
    case Kind::Double:
      break;
  }
  if (std::isinf(b.lo) && std::isinf(b.hi))
    return "any finite number" + (unit.empty() ? "" : " (" + unit.substr(1) + ")");
  std::string range = std::string(b.lo_open ? "(" : "[") + formatDouble(b.lo) + ", " +
                      formatDouble(b.hi) + (b.hi_open ? ")" : "]") + unit;
  return b.negative_ok ? "negative (off) or " + range : range;
}

// Short form of allowedText for the help table.
std::string helpRangeText(const Key& k) {
  if (k.access.kind == Kind::Choice) {
    std::string s;
    for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? "|" : "") + k.choices[i];
    return s;
  }
  if (k.access.kind == Kind::Int)
    return formatDouble(k.bounds.lo) + ".." + formatDouble(k.bounds.hi);
  std::string s = allowedText(k);
  if (k.bounds.negative_ok) s = "<0 (off) or " + s.substr(std::string("negative (off) or ").size());
  return s;
}

// "double" / "int" / "choice".
const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::Double:
      return "double";
    case Kind::Int:
      return "int";
    case Kind::Choice:
      return "choice";
  }
  return "?";
}

// Throws "KEY: value 'TEXT' (from SOURCE) PROBLEM; allowed: ...".
[[noreturn]] void failValue(const Key& k, const std::string& text, const std::string& source,
                            const std::string& problem) {
  throw ConfigError(std::string(k.name) + ": value '" + text + "' (from " + source + ") " +
                    problem + "; allowed: " + allowedText(k));
}

// The registry entry named `name`, or nullptr.
const Key* findKey(std::string_view name) {
  for (const Key& k : registry())
    if (name == k.name) return &k;
  return nullptr;
}

// True when `name` is the group part of some key ("gait").
bool isGroup(std::string_view name) {
  for (const Key& k : registry())
    if (groupOf(k.name) == name) return true;
  return false;
}

// Optimal-string-alignment edit distance (a swap of two neighbours counts 1).
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The closest key or group name to `name` if it is close (closestMatch), else "".
std::string suggestion(const std::string& name) {
  // Names compared with `name`, and the key or group each one suggests.
  std::vector<std::string> compared, suggested;
  const bool bare = name.find('.') == std::string::npos;
  for (const Key& k : registry()) {
    compared.push_back(k.name);
    suggested.push_back(k.name);
    // A bare leaf ("steps") is compared with the key's leaf too.
    if (bare) compared.push_back(leafOf(k.name)), suggested.push_back(k.name);
    if (std::find(suggested.begin(), suggested.end(), groupOf(k.name)) == suggested.end())
      compared.push_back(groupOf(k.name)), suggested.push_back(groupOf(k.name));
  }
  const std::optional<std::size_t> i = closestMatch(name, compared);
  return i ? suggested[*i] : "";
}

// Throws "unknown key 'NAME' in WHERE (did you mean 'X'?)" or lists the known keys of the group.
[[noreturn]] void failUnknownKey(const std::string& name, const std::string& where) {
  std::string msg = "unknown key '" + name + "' in " + where;
  const std::string guess = suggestion(name);
  if (!guess.empty()) {
    msg += " (did you mean '" + guess + "'?)";
  } else if (isGroup(groupOf(name))) {
    msg += "; keys under " + groupOf(name) + ":";
    for (const Key& k : registry())
      if (groupOf(k.name) == groupOf(name)) msg += std::string(" ") + k.name;
  } else {
    msg += "; key groups:";
    std::string last;
    for (const Key& k : registry())
      if (groupOf(k.name) != last) last = groupOf(k.name), msg += " " + last;
  }
  throw ConfigError(msg);
}

// Strict double: the whole text is a finite number ("1e-3" ok, "8x", "nan", "inf" not).
bool parseDouble(std::string_view s, double& out) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(out);
}

// Strict int: the whole text is a decimal integer that fits an int.
bool parseInt(std::string_view s, int& out) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

// True when x lies in the key's allowed numeric range.
bool inBounds(const Bounds& b, double x) {
  if (b.negative_ok && x < 0) return true;
  const bool lo_ok = b.lo_open ? x > b.lo : x >= b.lo;
  const bool hi_ok = b.hi_open ? x < b.hi : x <= b.hi;
  return lo_ok && hi_ok;
}

// Parses and range-checks `text` for key `k`; throws ConfigError naming key, value, source.
Value parseValue(const Key& k, const std::string& text, const std::string& source) {
  switch (k.access.kind) {
    case Kind::Double: {
      double d = 0;
      if (!parseDouble(text, d)) failValue(k, text, source, "is not a finite number");
      if (!inBounds(k.bounds, d)) failValue(k, text, source, "is out of range");
      return d;
    }
    case Kind::Int: {
      int i = 0;
      if (!parseInt(text, i)) failValue(k, text, source, "is not an integer");
      if (!inBounds(k.bounds, i)) failValue(k, text, source, "is out of range");
      return i;
    }
    case Kind::Choice:
      if (std::find(k.choices.begin(), k.choices.end(), text) == k.choices.end())
        failValue(k, text, source, "is not a valid choice");
      return text;
  }
  return {};
}

// Sets key `k` from text and records where the value came from.
void setKey(Config& config, const Key& k, const std::string& text, const std::string& source,
            Origins& origins) {
  k.access.set(config, parseValue(k, text, source));
  origins[k.name] = source;
}

// Where a key's current value came from, "default" when never set.
std::string originOf(const Origins& origins, const std::string& name) {
  const auto it = origins.find(name);
  return it == origins.end() ? "default" : it->second;
}

// Checks the relations between keys (after all overrides); throws ConfigError.
void checkRelations(const Config& c, const Origins& origins) {
  const double h = c.body.height_m;
  const std::string height_note =
      "for body.height " + formatDouble(h) + " m (from " + originOf(origins, "body.height") + ")";
  const double max_step = kStepPerLeg * kLegPerHeight * h;
  constexpr double kSlack = 1e-12;
  if (c.gait.step_length > max_step * (1 + kSlack)) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.6g", max_step);
    throw ConfigError("gait.step_length: value '" + formatDouble(c.gait.step_length) + "' (from " +
                      originOf(origins, "gait.step_length") + ") is too long " + height_note +
                      "; allowed: at most " + limit +
                      " m (0.6 x leg length, leg length ~ 0.53 x body.height)");
  }
  const double max_width = kMaxWidthPerHeight * h;
  if (c.gait.step_width < kMinStepWidth * (1 - kSlack) ||
      c.gait.step_width > max_width * (1 + kSlack)) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.6g", max_width);
    throw ConfigError("gait.step_width: value '" + formatDouble(c.gait.step_width) + "' (from " +
                      originOf(origins, "gait.step_width") + ") is outside the limits " +
                      height_note + "; allowed: [0.05, " + limit +
                      "] m (0.05 m to 0.35 x body.height)");
  }
}

// Splits "key=value" (spaces around either part ignored) and applies it without relation checks;
// `source` ("--set", "--vary gait.steps") names it in messages.
void applyOne(Config& config, const std::string& key_equals_value, const std::string& source,
              Origins& origins) {
  const auto trim = [](std::string s) {
    const auto first = s.find_first_not_of(" \t");
    const auto last = s.find_last_not_of(" \t");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  };
  const auto eq = key_equals_value.find('=');
  if (eq == std::string::npos)
    throw ConfigError(source + " '" + key_equals_value +
                      "': expected the form key=value, e.g. --set gait.steps=8");
  const std::string name = trim(key_equals_value.substr(0, eq));
  const std::string text = trim(key_equals_value.substr(eq + 1));
  const Key* k = findKey(name);
  if (!k) failUnknownKey(name, source);
  setKey(config, *k, text, source, origins);
}

// "file:line" of a YAML node.
std::string where(const std::string& path, const YAML::Node& node) {
  return path + ":" + std::to_string(node.Mark().line + 1);
}

// Describes a node that is not a scalar: "a map", "a list", "no value".
std::string describeNode(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  if (node.IsNull()) return "no value";
  return "value '" + node.Scalar() + "'";
}

// Reads a map node whose keys are under `prefix` ("" for the document) into `config`.
void readMap(const YAML::Node& map, const std::string& prefix, const std::string& path,
             Config& config, Origins& origins, std::set<std::string>& seen) {
  for (const auto& entry : map) {
    const YAML::Node& key_node = entry.first;
    const YAML::Node& value = entry.second;
    if (!key_node.IsScalar())
      throw ConfigError("a map key in " + where(path, key_node) + " is not a plain name");
    const std::string name = prefix.empty() ? key_node.Scalar() : prefix + "." + key_node.Scalar();
    if (!seen.insert(name).second)
      throw ConfigError("key '" + name + "' is given twice in " + path + " (again at line " +
                        std::to_string(key_node.Mark().line + 1) + ")");
    if (const Key* k = findKey(name)) {
      if (!value.IsScalar())
        throw ConfigError(name + ": expected a single value in " + where(path, key_node) +
                          ", got " + describeNode(value) + "; allowed: " + allowedText(*k));
      setKey(config, *k, value.Scalar(), where(path, value), origins);
    } else if (prefix.empty() && isGroup(name)) {
      // A group with every key commented out is null: nothing to read.
      if (value.IsNull()) continue;
      if (!value.IsMap())
        throw ConfigError(name + ": expected a map of " + name + ".* keys in " +
                          where(path, key_node) + ", got " + describeNode(value));
      readMap(value, name, path, config, origins, seen);
    } else {
      failUnknownKey(name, where(path, key_node));
    }
  }
}

// What a terse yaml-cpp error expected, in words ("" when its message says enough).
std::string yamlHint(const YAML::Exception& e) {
  const std::string line = std::to_string(e.mark.line + 1);
  if (e.msg == YAML::ErrorMsg::END_OF_MAP)
    return " (expected a key at the same indentation as the keys above it, or a deeper-indented "
           "value — check the indentation of line " + line + ")";
  if (e.msg == YAML::ErrorMsg::MAP_VALUE)
    return " (expected one value after a key, not another 'key:' — check line " + line +
           " for a second ':' or a key indented deeper than the keys above it)";
  return "";
}

// Reads YAML `text` into `config`; `source` names the text ("file.yaml") in messages.
void readText(const std::string& text, const std::string& source, Config& config,
              Origins& origins) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("config file '" + source + "' is not valid YAML: line " +
                      std::to_string(e.mark.line + 1) + ", column " +
                      std::to_string(e.mark.column + 1) + ": " + e.msg + yamlHint(e));
  }
  if (doc.IsNull()) return;
  if (!doc.IsMap())
    throw ConfigError("config file '" + source +
                      "' must hold a map of key groups (body:, gait:, ...), got " +
                      describeNode(doc));
  std::set<std::string> seen;
  readMap(doc, "", source, config, origins, seen);
}

// The whole text of the file at `path`; throws ConfigError naming the file.
std::string readFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ConfigError("config file '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) throw ConfigError("config file '" + path + "' is a directory");
  std::ifstream in(path);
  if (!in) throw ConfigError("config file '" + path + "' cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Config parseConfig(const std::string& yaml_text, const std::string& source_name,
                   const std::vector<std::string>& overrides,
                   const std::vector<LabelledOverride>& labelled) {
  Config config;
  Origins origins;
  readText(yaml_text, source_name, config, origins);
  for (const std::string& o : overrides) applyOne(config, o, "--set", origins);
  for (const LabelledOverride& o : labelled) applyOne(config, o.key_equals_value, o.source, origins);
  checkRelations(config, origins);
  return config;
}

Config loadConfig(const std::string& yaml_path, const std::vector<std::string>& overrides,
                  const std::vector<LabelledOverride>& labelled) {
  return parseConfig(yaml_path.empty() ? "" : readFile(yaml_path), yaml_path, overrides, labelled);
}

void applyOverride(Config& config, const std::string& key_equals_value) {
  Config updated = config;
  Origins origins;
  for (const Key& k : registry()) origins[k.name] = "current config";
  applyOne(updated, key_equals_value, "--set", origins);
  checkRelations(updated, origins);
  config = updated;
}

void validateConfig(const Config& config) {
  Origins origins;
  for (const Key& k : registry()) {
    origins[k.name] = "config";
    parseValue(k, formatValue(k.access.get(config)), "config");
  }
  checkRelations(config, origins);
}

std::string toYaml(const Config& config) {
  std::string out = "# armswing run configuration: every key, SI units (armswing walk --help).\n";
  std::string group;
  for (const Key& k : registry()) {
    if (groupOf(k.name) != group) {
      group = groupOf(k.name);
      out += group + ":\n";
    }
    std::string line = "  " + leafOf(k.name) + ": " + formatValue(k.access.get(config));
    line.resize(std::max<std::size_t>(line.size() + 2, 36), ' ');
    out += line + "# " + (*k.unit ? std::string(k.unit) + "; " : "") + k.meaning + "\n";
  }
  return out;
}

std::string configKeysHelp() {
  struct Row {
    std::string name, kind, def, range, meaning;
  };
  const Config defaults;
  std::vector<Row> rows;
  std::size_t w_name = 0, w_def = 0, w_range = 0;
  for (const Key& k : registry()) {
    rows.push_back({k.name, kindName(k.access.kind),
                    "default " + formatValue(k.access.get(defaults)), helpRangeText(k), k.meaning});
    w_name = std::max(w_name, rows.back().name.size());
    w_def = std::max(w_def, rows.back().def.size());
    w_range = std::max(w_range, rows.back().range.size());
  }
  const auto pad = [](const std::string& s, std::size_t w) {
    return s + std::string(w - s.size(), ' ');
  };
  std::string out;
  for (const Row& r : rows)
    out += "  " + pad(r.name, w_name) + "  " + pad(r.kind, 6) + "  " + pad(r.def, w_def) + "  " +
           pad(r.range, w_range) + "  " + r.meaning + "\n";
  return out;
}

std::vector<std::string> configKeyNames() {
  std::vector<std::string> names;
  for (const Key& k : registry()) names.emplace_back(k.name);
  return names;
}

bool operator==(const Config& a, const Config& b) {
  for (const Key& k : registry())
    if (k.access.get(a) != k.access.get(b)) return false;
  return true;
}

std::optional<std::size_t> closestMatch(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  std::optional<std::size_t> best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const std::size_t d = editDistance(name, candidates[i]);
    if (d < best_d) best_d = d, best = i;
  }
  const std::size_t limit = std::min<std::size_t>(3, std::max<std::size_t>(1, name.size() / 3));
  return best_d <= limit ? best : std::nullopt;
}

std::string toString(FootMomentMode mode) { return std::get<std::string>(toValue(mode)); }

}  // namespace armswing::experiment
