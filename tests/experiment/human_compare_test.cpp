// `armswing compare`: a summary.json fixture (tests/experiment/fixtures/compare_run) gives the
// expected inside / outside / no-value rows against the shipped human reference, band edges
// inclusive; the command prints the table with the count as its last line, writes compare.json
// and compare.md (and the figures when Python with matplotlib is there); bad input (a missing run
// directory, no summary.json, a summary that is not JSON, a broken reference file) exits 2 naming
// the file and leaves nothing at --out.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "../support/run_armswing.hpp"
#include "experiment/human_compare.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

const std::string kFixture = std::string(ARMSWING_SOURCE_DIR) + "/tests/experiment/fixtures/compare_run";

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("armswing_compare_" + name + "_" + std::to_string(::getpid()));
}

// Writes `text` to `path` (its folder created).
void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// Nothing at `out` and no staging directory beside it.
void expectNothingWritten(const fs::path& out) {
  EXPECT_FALSE(fs::exists(out)) << out;
  const std::string staging = "." + out.filename().string() + ".partial";
  for (const auto& entry : fs::directory_iterator(out.parent_path())) {
    EXPECT_NE(entry.path().filename().string().rfind(staging, 0), 0u) << entry.path();
  }
}

// The fixture's expected verdicts: band edges count as inside, a null value has none.
const std::map<std::string, std::string> kExpected = {
    {"shoulder_flex_range_left", "inside"},       {"shoulder_flex_range_right", "outside"},
    {"shoulder_abd_range_left", "inside"},        {"shoulder_abd_range_right", "outside"},
    {"shoulder_rot_range_left", "inside"},        {"shoulder_rot_range_right", "outside"},
    {"elbow_flex_range_left", "inside"},          {"elbow_flex_range_right", "outside"},
    {"elbow_flex_min_left", "inside"},            {"elbow_flex_min_right", "outside"},
    {"elbow_flex_max_left", "inside"},            {"elbow_flex_max_right", "no value"},
    {"shoulder_stride_to_step_left", "inside"},   {"shoulder_stride_to_step_right", "outside"},
    {"corr_opposite_hip_left", "inside"},         {"corr_opposite_hip_right", "outside"},
    {"free_moment_peak_left", "inside"},          {"free_moment_peak_right", "outside"},
    {"angular_momentum_cancellation", "reference"},
};

TEST(HumanCompare, TheShippedReferenceNamesEveryMeasureOnceWithItsSource) {
  const HumanReference ref = loadHumanReference(defaultHumanReferencePath());
  EXPECT_FALSE(ref.band_source.empty());
  std::set<std::string> ids;
  for (const ReferenceMeasure& r : ref.measures) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_FALSE(r.source.empty()) << r.id;
    EXPECT_FALSE(r.human.empty()) << r.id;
  }
  for (const auto& [id, verdict] : kExpected) EXPECT_TRUE(ids.count(id)) << id;
  EXPECT_EQ(ids.size(), kExpected.size());
}

TEST(HumanCompare, AFixtureSummaryGivesTheExpectedRows) {
  const Comparison c =
      compareWithPeople(kFixture, loadRunSummary(kFixture), loadHumanReference(defaultHumanReferencePath()));
  EXPECT_EQ(c.run_status, "finished");
  EXPECT_TRUE(c.steady_valid);
  EXPECT_EQ(c.steps_planned, 20);
  ASSERT_EQ(c.rows.size(), kExpected.size());
  for (const ComparisonRow& row : c.rows) EXPECT_EQ(toString(row.verdict), kExpected.at(row.ref.id)) << row.ref.id;
  EXPECT_EQ(c.inside, 9);
  EXPECT_EQ(c.banded, 18);
  // The cancellation is shown in percent (scale 100).
  EXPECT_DOUBLE_EQ(*c.rows.back().value, 80.0);
}

TEST(HumanCompare, ARunWithoutASteadyStateHasNoValues) {
  const Comparison c = compareWithPeople("x", nlohmann::json::parse(R"({"status": "fell", "steady_state": {
      "valid": false, "arms": {"left": null, "right": null}, "free_moment_peak_Nm": {"left": null}}})"),
                                         loadHumanReference(defaultHumanReferencePath()));
  EXPECT_FALSE(c.steady_valid);
  EXPECT_EQ(c.inside, 0);
  for (const ComparisonRow& row : c.rows) {
    EXPECT_FALSE(row.value.has_value()) << row.ref.id;
    EXPECT_TRUE(row.verdict == Verdict::NoValue || row.verdict == Verdict::ReferenceOnly) << row.ref.id;
  }
  EXPECT_NE(comparisonConsole(c).find("0 of 18 measures inside"), std::string::npos);
}

TEST(HumanCompare, ABrokenReferenceFileIsBadInputNamingItAndTheMeasure) {
  const fs::path path = tempPath("reference") / "ref.yaml";
  const std::string entry = "measures:\n  - {id: a, measure: m, summary: /x, unit: deg, human: h, source: s";
  const auto expectRefused = [&](const std::string& yaml, const std::string& text) {
    writeFile(path, yaml);
    try {
      loadHumanReference(path.string());
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expectRefused(entry + ", low: 5, high: 1}\n", "('a'): its band has low > high");
  expectRefused(entry + ", low: five}\n", "'low' is not a finite number");
  expectRefused("measures:\n  - {id: a, measure: m, unit: deg, human: h, source: s}\n", "'summary' is missing");
  expectRefused(entry + "}\n" + entry.substr(entry.find("  -")) + "}\n", "'a' appears twice");
  expectRefused("band_source: x\n", "no list 'measures'");
  expectRefused(entry, "line ");  // a YAML syntax error: the flow map is never closed
  fs::remove_all(path.parent_path());
  try {
    loadHumanReference(path.string());
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
}

TEST(HumanCompareCommand, PrintsTheTableWritesBothFilesAndCountsInTheLastLine) {
  const fs::path out = tempPath("out");
  const test::CommandResult r = test::runArmswing("compare " + kFixture + " --out " + out.string() + " --no-figures");
  ASSERT_EQ(r.status, 0) << r.output;
  std::string last = r.output.substr(0, r.output.find_last_not_of('\n') + 1);
  last = last.substr(last.rfind('\n') + 1);
  EXPECT_EQ(last, "9 of 18 measures inside the human bands (1 without a value; 1 for reference only)") << r.output;
  EXPECT_NE(r.output.find("Almosnino 2009"), std::string::npos) << r.output;
  std::ifstream f(out / "compare.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["inside"], 9);
  for (const nlohmann::json& row : j["rows"]) EXPECT_EQ(row["verdict"], kExpected.at(row["id"])) << row.dump();
  std::ifstream md(out / "compare.md");
  const std::string page((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("| measure | human | band | source | armswing | |"), std::string::npos) << page;
  EXPECT_FALSE(fs::exists(out / "arm_ranges.png"));
  fs::remove_all(out);
}

TEST(HumanCompareCommand, BadInputExitsTwoNamingTheFileAndWritesNothing) {
  const fs::path out = tempPath("bad_out");
  const auto expectBad = [&](const std::string& args, const std::string& text) {
    const test::CommandResult r = test::runArmswing("compare " + args + " --out " + out.string() + " --no-figures");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << "'" << text << "' not in: " << r.output;
    expectNothingWritten(out);
  };
  const fs::path missing = tempPath("no_such_run");
  expectBad(missing.string(), "'" + missing.string() + "' does not exist");
  const fs::path empty = tempPath("empty_run");
  fs::create_directories(empty);
  expectBad(empty.string(), (empty / "summary.json").string() + ": no such file");
  writeFile(empty / "summary.json", "{ not json");
  expectBad(empty.string(), (empty / "summary.json").string() + ": not readable as JSON");
  const fs::path ref = tempPath("bad_ref.yaml");
  writeFile(ref, "band_source: x\n");
  expectBad(kFixture + " --reference " + ref.string(), ref.string() + ": no list 'measures'");
  fs::remove_all(empty);
  fs::remove(ref);
}

TEST(HumanCompareCommand, DrawsTheFiguresWhenPythonCan) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib, numpy' > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no /usr/bin/python3 with matplotlib and numpy";
  }
  const fs::path out = tempPath("figures");
  // The fixture has no timeseries.csv: arm_vs_hip shows the human curves and says why armswing's are missing.
  const test::CommandResult r = test::runArmswing("compare " + kFixture + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"arm_ranges.png", "arm_vs_hip.png", "compare.json", "compare.md"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_GT(fs::file_size(out / "arm_ranges.png"), 10000u);
  fs::remove_all(out);
}

}  // namespace
}  // namespace armswing::experiment
