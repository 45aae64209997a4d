#include "experiment/human_compare.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace armswing::experiment {

namespace fs = std::filesystem;

namespace {

// Bad input about `path`: std::invalid_argument with the file named first.
std::invalid_argument badInput(const std::string& path, const std::string& what) {
  return std::invalid_argument(path + ": " + what);
}

// A required text key of a measure.
std::string text(const YAML::Node& node, const char* key, const std::string& path, const std::string& where) {
  const YAML::Node v = node[key];
  if (!v || !v.IsScalar() || v.as<std::string>().empty()) throw badInput(path, where + ": key '" + key + "' is missing or empty");
  return v.as<std::string>();
}

// An optional number key of a measure (finite).
std::optional<double> number(const YAML::Node& node, const char* key, const std::string& path, const std::string& where) {
  const YAML::Node v = node[key];
  if (!v) return std::nullopt;
  try {
    const double x = v.as<double>();
    if (std::isfinite(x)) return x;
  } catch (const YAML::Exception&) {
  }
  throw badInput(path, where + ": key '" + key + "' is not a finite number");
}

// One measure of the reference file; `where` names it in messages.
ReferenceMeasure readMeasure(const YAML::Node& node, const std::string& path, const std::string& where) {
  if (!node.IsMap()) throw badInput(path, where + " is not a map of keys");
  ReferenceMeasure r;
  r.id = text(node, "id", path, where);
  const std::string at = where + " ('" + r.id + "')";
  r.measure = text(node, "measure", path, at);
  r.summary_key = text(node, "summary", path, at);
  try {
    if (r.summary_key[0] != '/') throw std::invalid_argument("no leading '/'");
    nlohmann::json::json_pointer check(r.summary_key);
  } catch (const std::exception&) {
    throw badInput(path, at + ": key 'summary' ('" + r.summary_key + "') is not a JSON pointer such as /steady_state/...");
  }
  r.unit = text(node, "unit", path, at);
  r.scale = number(node, "scale", path, at).value_or(1.0);
  r.low = number(node, "low", path, at);
  r.high = number(node, "high", path, at);
  if (r.low && r.high && *r.low > *r.high) throw badInput(path, at + ": its band has low > high");
  r.human = text(node, "human", path, at);
  r.source = text(node, "source", path, at);
  return r;
}

// True when x lies in r's band (an unbounded end always holds).
bool inBand(const ReferenceMeasure& r, double x) { return (!r.low || x >= *r.low) && (!r.high || x <= *r.high); }

// A value for a table: 3 significant figures or so (no exponent for the sizes measures have),
// more where fewer would round it across its band's edge (12.01 against ≤ 12 shows as 12.01).
std::string formatValue(const ReferenceMeasure& r, double x) {
  const double a = std::abs(x);
  int decimals = a >= 100 ? 0 : a >= 10 ? 1 : 2;
  char buf[48];
  for (;; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    if (decimals >= 6 || inBand(r, std::strtod(buf, nullptr)) == inBand(r, x)) return buf;
  }
}

// The band in words: "8 … 30", "≤ 10", "≥ 0.8", or "—" for none.
std::string formatBand(const ReferenceMeasure& r) {
  char buf[64];
  if (r.low && r.high) {
    std::snprintf(buf, sizeof buf, "%g … %g", *r.low, *r.high);
  } else if (r.high) {
    std::snprintf(buf, sizeof buf, "≤ %g", *r.high);
  } else if (r.low) {
    std::snprintf(buf, sizeof buf, "≥ %g", *r.low);
  } else {
    return "—";
  }
  return buf;
}

// The measure with its unit, "shoulder flexion range, left arm (deg)".
std::string measureWithUnit(const ReferenceMeasure& r) {
  return r.unit == "–" ? r.measure : r.measure + " (" + r.unit + ")";
}

// The cells of a row: measure, human, band, source, armswing, verdict.
std::array<std::string, 6> cells(const ComparisonRow& row) {
  return {measureWithUnit(row.ref), row.ref.human, formatBand(row.ref), row.ref.source,
          row.value ? formatValue(row.ref, *row.value) : "n/a", toString(row.verdict)};
}

// The count line: "N of M measures inside the human bands (…)".
std::string countLine(const Comparison& c) {
  const long reference_only = std::count_if(c.rows.begin(), c.rows.end(),
                                            [](const ComparisonRow& r) { return r.verdict == Verdict::ReferenceOnly; });
  const long no_value =
      std::count_if(c.rows.begin(), c.rows.end(), [](const ComparisonRow& r) { return r.verdict == Verdict::NoValue; });
  char buf[200];
  std::snprintf(buf, sizeof buf, "%d of %d measures inside the human bands (%ld without a value; %ld for reference only)",
                c.inside, c.banded, no_value, reference_only);
  return buf;
}

// Characters of UTF-8 text (code points), for aligning columns.
size_t width(const std::string& s) {
  return static_cast<size_t>(std::count_if(s.begin(), s.end(), [](char ch) { return (ch & 0xC0) != 0x80; }));
}

// `s` padded with spaces to `w` characters.
std::string pad(const std::string& s, size_t w) { return s + std::string(w > width(s) ? w - width(s) : 0, ' '); }

// Text for a Markdown table cell ('|' escaped).
std::string mdCell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

constexpr std::array<const char*, 6> kHeader = {"measure", "human", "band", "source", "armswing", ""};

}  // namespace

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::Inside: return "inside";
    case Verdict::Outside: return "outside";
    case Verdict::NoValue: return "no value";
    case Verdict::ReferenceOnly: return "reference";
  }
  return "?";
}

std::string defaultHumanReferencePath() { return ARMSWING_DATA_DIR "/human_arm_reference.yaml"; }

HumanReference loadHumanReference(const std::string& path) {
  HumanReference ref;
  ref.path = path;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw badInput(path, "cannot read the human reference file");
  } catch (const YAML::Exception& e) {
    throw badInput(path, "line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["measures"] || !root["measures"].IsSequence() || root["measures"].size() == 0) {
    throw badInput(path, "no list 'measures' of reference measures");
  }
  ref.band_source = root["band_source"] ? root["band_source"].as<std::string>() : "";
  std::set<std::string> ids;
  for (size_t i = 0; i < root["measures"].size(); ++i) {
    ReferenceMeasure r = readMeasure(root["measures"][i], path, "measure " + std::to_string(i + 1));
    if (!ids.insert(r.id).second) throw badInput(path, "measure id '" + r.id + "' appears twice");
    ref.measures.push_back(std::move(r));
  }
  return ref;
}

nlohmann::json loadRunSummary(const std::string& run_dir) {
  if (!fs::is_directory(run_dir)) throw std::invalid_argument("run directory '" + run_dir + "' does not exist");
  const fs::path path = fs::path(run_dir) / "summary.json";
  if (!fs::exists(path)) {
    std::string hint;
    if (fs::exists(fs::path(run_dir) / "comparison.json")) hint = " (a reproduce directory: give one of its runs, e.g. " + run_dir + "/dynamic_zero)";
    if (fs::exists(fs::path(run_dir) / "study.json")) hint = " (a study or sweep directory: give one of its points/<id> run directories)";
    throw std::invalid_argument(path.string() + ": no such file: '" + run_dir + "' is not an armswing run directory" + hint);
  }
  std::ifstream f(path);
  try {
    nlohmann::json j = nlohmann::json::parse(f);
    if (!j.is_object()) throw std::invalid_argument(path.string() + ": not a JSON object");
    return j;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path.string() + ": not readable as JSON: " + e.what());
  }
}

Comparison compareWithPeople(const std::string& run_dir, const nlohmann::json& summary, const HumanReference& reference) {
  Comparison c;
  c.run_dir = run_dir;
  c.run_status = summary.value("status", std::string("?"));
  const nlohmann::json::json_pointer valid_key("/steady_state/valid");
  c.steady_valid = summary.contains(valid_key) && summary[valid_key].is_boolean() && summary[valid_key].get<bool>();
  c.steps_planned = summary.contains("steps_planned") && summary["steps_planned"].is_number_integer()
                        ? summary["steps_planned"].get<int>()
                        : 0;
  c.reference_path = reference.path;
  c.band_source = reference.band_source;
  for (const ReferenceMeasure& r : reference.measures) {
    ComparisonRow row;
    row.ref = r;
    const nlohmann::json::json_pointer key(r.summary_key);
    if (summary.contains(key) && summary[key].is_number()) {
      const double x = summary[key].get<double>() * r.scale;
      if (std::isfinite(x)) row.value = x;
    }
    const bool banded = r.low || r.high;
    if (!banded) {
      row.verdict = Verdict::ReferenceOnly;
    } else if (!row.value) {
      row.verdict = Verdict::NoValue;
    } else {
      row.verdict = inBand(r, *row.value) ? Verdict::Inside : Verdict::Outside;
    }
    c.banded += banded;
    c.inside += row.verdict == Verdict::Inside;
    c.rows.push_back(std::move(row));
  }
  return c;
}

std::string comparisonJson(const Comparison& c) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["run_dir"] = c.run_dir;
  j["run_status"] = c.run_status;
  j["steady_state_valid"] = c.steady_valid;
  j["steps_planned"] = c.steps_planned;
  j["reference"] = c.reference_path;
  j["band_source"] = c.band_source;
  j["inside"] = c.inside;
  j["banded"] = c.banded;
  j["rows"] = ordered_json::array();
  const auto opt = [](const std::optional<double>& x) { return x ? ordered_json(*x) : ordered_json(nullptr); };
  for (const ComparisonRow& r : c.rows) {
    j["rows"].push_back({{"id", r.ref.id},
                         {"measure", r.ref.measure},
                         {"unit", r.ref.unit},
                         {"human", r.ref.human},
                         {"source", r.ref.source},
                         {"low", opt(r.ref.low)},
                         {"high", opt(r.ref.high)},
                         {"value", opt(r.value)},
                         {"verdict", toString(r.verdict)}});
  }
  return j.dump(2) + "\n";
}

std::string comparisonMarkdown(const Comparison& c) {
  std::ostringstream out;
  out << "# " << c.run_dir << " against people\n\n";
  out << "Run status: " << c.run_status << (c.steady_valid ? "" : " (no valid steady state: its measures have no value)")
      << ". Human values and sources: `" << c.reference_path << "`; bands: " << c.band_source << ".\n\n";
  out << "| measure | human | band | source | armswing | |\n|---|---|---|---|---|---|\n";
  for (const ComparisonRow& r : c.rows) {
    out << "|";
    for (const std::string& cell : cells(r)) out << " " << mdCell(cell) << " |";
    out << "\n";
  }
  out << "\n" << countLine(c) << ".\n";
  return out.str();
}

std::string comparisonConsole(const Comparison& c) {
  std::array<size_t, 6> w{};
  for (size_t k = 0; k < w.size(); ++k) w[k] = width(kHeader[k]);
  for (const ComparisonRow& r : c.rows) {
    const std::array<std::string, 6> row = cells(r);
    for (size_t k = 0; k < w.size(); ++k) w[k] = std::max(w[k], width(row[k]));
  }
  std::string out = c.run_dir + " against people (status " + c.run_status + "; bands: " + c.band_source + ")\n";
  const auto line = [&](const std::array<std::string, 6>& row) {
    std::string s = " ";
    for (size_t k = 0; k < row.size(); ++k) s += (k ? "  " : " ") + (k + 1 < row.size() ? pad(row[k], w[k]) : row[k]);
    out += s.substr(0, s.find_last_not_of(' ') + 1) + "\n";
  };
  line({kHeader[0], kHeader[1], kHeader[2], kHeader[3], kHeader[4], kHeader[5]});
  for (const ComparisonRow& r : c.rows) line(cells(r));
  out += countLine(c) + "\n";
  return out;
}

}  // namespace armswing::experiment
