// A walk set beside people: each measure of the human reference (data/human_arm_reference.yaml:
// the value in words, its source and a band) next to the run's value from its summary.json, inside
// or outside the band. `armswing compare` prints the table and writes it as compare.json and
// compare.md (docs/against_people.md).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace armswing::experiment {

// One measure of the human reference.
struct ReferenceMeasure {
  // Unique name, e.g. "shoulder_flex_range_left".
  std::string id;
  // What it is, in words.
  std::string measure;
  // Where its value is in summary.json, a JSON pointer ("/steady_state/arms/left/...").
  std::string summary_key;
  // Unit the value is shown in, and the factor from the summary's value to it.
  std::string unit;
  double scale = 1.0;
  // The band, inclusive, in `unit`; a missing end is unbounded; neither: reference only.
  std::optional<double> low, high;
  // The human value in words, and its short citation.
  std::string human, source;
};

// The human reference: its measures and where their bands come from.
struct HumanReference {
  // The file it was read from.
  std::string path;
  // Source of the bands (e.g. "issue 12, Done when").
  std::string band_source;
  std::vector<ReferenceMeasure> measures;
};

// Where a run's value lies.
enum class Verdict { Inside, Outside, NoValue, ReferenceOnly };

// "inside", "outside", "no value", "reference".
const char* toString(Verdict v);

// One row of the comparison.
struct ComparisonRow {
  ReferenceMeasure ref;
  // The run's value in ref.unit (none: null or missing in the summary).
  std::optional<double> value;
  Verdict verdict = Verdict::NoValue;
};

// A run set beside the human reference.
struct Comparison {
  // The run directory, its summary's status and whether its steady state was valid.
  std::string run_dir, run_status;
  bool steady_valid = false;
  // Planned steps (the figures' steady state is steps 3 … N−2).
  int steps_planned = 0;
  std::string reference_path, band_source;
  std::vector<ComparisonRow> rows;
  // Rows inside their band, and rows with a band (the rest are reference only).
  int inside = 0, banded = 0;
};

// The reference file shipped with armswing (data/human_arm_reference.yaml).
std::string defaultHumanReferencePath();

// Reads a human reference file. Throws std::invalid_argument naming the file, and the measure and
// key, for a missing or unreadable file, a missing key, a bad number, a band with low > high, a
// duplicate id or a summary key that is not a JSON pointer.
HumanReference loadHumanReference(const std::string& path);

// Reads RUN_DIR/summary.json. Throws std::invalid_argument naming the directory or the file when the
// directory does not exist, holds no summary.json (a reproduce or sweep directory is pointed to its
// runs) or it is not JSON.
nlohmann::json loadRunSummary(const std::string& run_dir);

// Sets a run's summary beside the reference.
Comparison compareWithPeople(const std::string& run_dir, const nlohmann::json& summary, const HumanReference& reference);

// The comparison as JSON text (compare.json).
std::string comparisonJson(const Comparison& c);

// The comparison as a Markdown page (compare.md): the table and the count.
std::string comparisonMarkdown(const Comparison& c);

// The comparison as a console table; its last line counts the measures inside their bands.
std::string comparisonConsole(const Comparison& c);

}  // namespace armswing::experiment
