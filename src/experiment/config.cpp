// Run configuration: YAML loading, --set overrides, range and relation checks and YAML output,
// all driven by the key registry (config_registry.cpp).
#include "experiment/config.hpp"

#include "experiment/config_registry.hpp"
#include "gait/speed_relation.hpp"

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
#include <variant>

namespace armswing::experiment {
namespace {

using namespace config_registry;

// Leg length estimate from stature (hip to ankle), fraction of body.height.
constexpr double kLegPerHeight = 0.53;
// Longest step as a fraction of the leg length estimate.
constexpr double kStepPerLeg = 0.6;
// Longest step with rolling feet (gait.feet = roll), in leg lengths: the heel strike and toe-off
// reach about a foot length further.
constexpr double kRollingStepPerLeg = 0.95;
// Narrowest step width, m.
constexpr double kMinStepWidth = 0.05;
// Widest step width as a fraction of body.height.
constexpr double kMaxWidthPerHeight = 0.35;

// Where each key's value came from ("file:line", "--set", ...), for error messages.
using Origins = std::map<std::string, std::string>;

// Throws "KEY: value 'TEXT' (from SOURCE) PROBLEM; allowed: ...".
[[noreturn]] void failValue(const Key& k, const std::string& text, const std::string& source,
                            const std::string& problem) {
  throw ConfigError(std::string(k.name) + ": value '" + text + "' (from " + source + ") " +
                    problem + "; allowed: " + allowedText(k));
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

// True when a key's value was given in a file or an override (not a default, and not carried
// over from a config being edited).
bool givenExplicitly(const Origins& origins, const std::string& name) {
  const std::string origin = originOf(origins, name);
  return origin != "default" && origin != "current config";
}

// gait.speed sets whichever of gait.step_length and gait.half_period was not given (both from the
// human stride time when neither was); when both were given they must agree with it to 0.5 %.
// The derived values are range-checked as if given. Throws ConfigError naming the keys.
void resolveSpeed(Config& c, Origins& origins) {
  Config::Gait& g = c.gait;
  if (g.speed <= 0.0) return;
  const bool length_given = givenExplicitly(origins, "gait.step_length");
  const bool period_given = givenExplicitly(origins, "gait.half_period");
  const std::string from = "gait.speed " + formatDouble(g.speed) + " m/s";
  if (length_given && period_given) {
    const double implied = g.step_length / g.half_period;
    if (std::abs(implied - g.speed) <= 0.005 * g.speed) return;
    throw ConfigError("gait.speed: value '" + formatDouble(g.speed) + "' (from " + originOf(origins, "gait.speed") +
                      ") contradicts gait.step_length '" + formatDouble(g.step_length) + "' (from " +
                      originOf(origins, "gait.step_length") + ") and gait.half_period '" +
                      formatDouble(g.half_period) + "' (from " + originOf(origins, "gait.half_period") +
                      "), which make " + formatDouble(implied) +
                      " m/s; allowed: give at most one of gait.step_length and gait.half_period with gait.speed");
  }
  if (!length_given && !period_given) g.half_period = 0.5 * gait::strideTimeForSpeed(g.speed, c.body.height_m);
  if (length_given) g.half_period = g.step_length / g.speed;
  if (!length_given) g.step_length = g.speed * g.half_period;
  for (const char* name : {"gait.step_length", "gait.half_period"}) {
    const Key& k = *findKey(name);
    if (!givenExplicitly(origins, name)) {
      parseValue(k, formatValue(k.access.get(c)), from);
      origins[name] = from;
    }
  }
}

// Checks the relations between keys (after all overrides); throws ConfigError.
void checkRelations(const Config& c, const Origins& origins) {
  const double h = c.body.height_m;
  const std::string height_note =
      "for body.height " + formatDouble(h) + " m (from " + originOf(origins, "body.height") + ")";
  const double max_step = (c.gait.feet == FootKind::Roll ? kRollingStepPerLeg : kStepPerLeg) * kLegPerHeight * h;
  constexpr double kSlack = 1e-12;
  if (c.gait.step_length > max_step * (1 + kSlack)) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.6g", max_step);
    throw ConfigError("gait.step_length: value '" + formatDouble(c.gait.step_length) + "' (from " +
                      originOf(origins, "gait.step_length") + ") is too long " + height_note +
                      "; allowed: at most " + limit +
                      (c.gait.feet == FootKind::Roll ? " m (0.95 x leg length with gait.feet roll"
                                                     : " m (0.6 x leg length with flat feet") +
                      ", leg length ~ 0.53 x body.height)");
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
  resolveSpeed(config, origins);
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
  resolveSpeed(updated, origins);
  checkRelations(updated, origins);
  config = updated;
}

void validateConfig(const Config& config) {
  Origins origins;
  for (const Key& k : registry()) {
    origins[k.name] = "config";
    parseValue(k, formatValue(k.access.get(config)), "config");
  }
  // Every key counts as given here, so this only checks gait.speed against the step length and
  // half period (on a copy: resolving must not change the config being validated).
  Config resolved = config;
  resolveSpeed(resolved, origins);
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

}  // namespace armswing::experiment
