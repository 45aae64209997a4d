// `armswing study` end to end on the local backend: --dry-run lists the points and writes nothing,
// the same seed draws the same samples, a bad point exits 2 with nothing written, --resume rewrites
// a byte-identical table without walking again, and a point that falls or whose walk fails is a row
// with its status and reason while the study exits 0; a walk past --timeout is stopped and its row
// says timed out; bad Slurm options exit 2 with nothing written; the Slurm --dry-run writes and
// prints the job array (the cluster itself: tests/slurm).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../support/run_armswing.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json jsonOf(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

fs::path tempDir(const std::string& name) {
  return fs::temp_directory_path() / ("armswing_studycmd_" + name + "_" + std::to_string(::getpid()));
}

// `armswing study` on the dynamic preset with `args`.
armswing::test::CommandResult study(const std::string& args) {
  return armswing::test::runArmswing("study --config " + std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml " + args);
}

TEST(StudyCommand, DryRunListsThePointsWritesNothingAndSamplesRepeat) {
  const fs::path out = tempDir("dry");
  const std::string args = "--sample body.height=normal:1.75:0.07 --samples 3 --seed 7 --dry-run --out " + out.string();
  const auto a = study(args), b = study(args);
  ASSERT_EQ(a.status, 0) << a.output;
  EXPECT_EQ(a.output, b.output);
  EXPECT_NE(a.output.find("3 points"), std::string::npos) << a.output;
  EXPECT_NE(a.output.find("0002_body.height="), std::string::npos) << a.output;
  EXPECT_NE(a.output, study("--sample body.height=normal:1.75:0.07 --samples 3 --seed 8 --dry-run --out " + out.string()).output);
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyCommand, ABadPointExits2NamingItAndWritesNothing) {
  const fs::path out = tempDir("bad");
  const auto r = study("--grid gait.step_length=0.25,0.3 --grid gait.steps=4,-1 --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("point 0001_gait.step_length=0.25_gait.steps=-1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("allowed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const auto unknown = study("--grid gait.step_lenght=0.25 --out " + out.string());
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("gait.step_length"), std::string::npos) << unknown.output;  // did you mean
  const auto sample = study("--sample body.height=normal:1.75:-1 --samples 2 --out " + out.string());
  EXPECT_EQ(sample.status, 2) << sample.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(StudyCommand, ResumeRewritesAnIdenticalTableWithoutWalking) {
  const fs::path out = tempDir("resume");
  const std::string args = "--grid gait.step_length=0.25,0.3 --set gait.steps=4 --jobs 2 --out " + out.string();
  const auto first = study(args);
  ASSERT_EQ(first.status, 0) << first.output;
  const std::string csv = slurp(out / "study.csv"), json = slurp(out / "study.json");
  const nlohmann::json table = nlohmann::json::parse(json);
  ASSERT_EQ(table["points"].size(), 2u);
  for (const auto& row : table["points"]) {
    EXPECT_EQ(row["status"], "finished") << row.dump();
    EXPECT_TRUE(row.contains("arms_left_shoulder_abd_deg_range")) << row.dump();  // null: 4 steps have no steady state
    EXPECT_TRUE(row.contains("free_moment_peak_left_Nm")) << row.dump();
  }
  EXPECT_TRUE(fs::exists(out / "points" / "0001_gait.step_length=0.3" / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "figures" / "distance_m.png"));
  EXPECT_EQ(csv.find(out.string()), std::string::npos);  // no absolute paths in the table

  const auto again = study(args + " --resume");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(slurp(out / "study.csv"), csv);
  EXPECT_EQ(slurp(out / "study.json"), json);
  EXPECT_EQ(jsonOf(out / "study_timing.json")["walked"], 0);
  EXPECT_EQ(jsonOf(out / "study_timing.json")["reused"], 2);

  // A removed point is walked again, to the same table.
  fs::remove_all(out / "points" / "0000_gait.step_length=0.25");
  ASSERT_EQ(study(args + " --resume").status, 0);
  EXPECT_EQ(jsonOf(out / "study_timing.json")["walked"], 1);
  EXPECT_EQ(slurp(out / "study.csv"), csv);

  // A point whose config differs from its run directory's is walked again.
  const auto other = study("--grid gait.step_length=0.25,0.3 --set gait.steps=5 --jobs 2 --no-figures --resume --out " +
                           out.string());
  ASSERT_EQ(other.status, 0) << other.output;
  EXPECT_EQ(jsonOf(out / "study_timing.json")["walked"], 2);
  fs::remove_all(out);
}

TEST(StudyCommand, FallsAndFailedWalksAreRowsWithTheirReasons) {
  const fs::path out = tempDir("fail");
  // Point 0002's run directory is blocked by a file that is not a run directory: its walk refuses.
  fs::create_directories(out / "points" / "0002_ground.friction=1");
  std::ofstream(out / "points" / "0002_ground.friction=1" / "notes.txt") << "not a run\n";
  const auto r = study("--grid ground.friction=0.08,0.5,1 --set gait.steps=4 --jobs 2 --no-figures --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json points = jsonOf(out / "study.json")["points"];
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0]["status"], "fell") << points[0].dump();
  EXPECT_FALSE(points[0]["reason"].get<std::string>().empty());
  EXPECT_EQ(points[1]["status"], "finished") << points[1].dump();
  EXPECT_EQ(points[2]["status"], "error") << points[2].dump();
  EXPECT_NE(points[2]["reason"].get<std::string>().find("exited with status 1"), std::string::npos) << points[2].dump();
  EXPECT_NE(r.output.find("2 of 3 points did not finish"), std::string::npos) << r.output;
  const std::string csv = slurp(out / "study.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("point,ground.friction,status,reason,", 0), 0u) << csv;
  fs::remove_all(out);
}

TEST(StudyCommand, AWalkPastTheTimeoutIsStoppedAndItsRowSaysSo) {
  const fs::path out = tempDir("timeout");
  // 0.05 s: far below the 4-step walk's own (about 0.5 s wall, 0.1 s of it planning).
  const auto r = study("--grid gait.step_length=0.25 --set gait.steps=4 --timeout 0.05 --no-figures --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json points = jsonOf(out / "study.json")["points"];
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0]["status"], "timed_out") << points[0].dump();
  EXPECT_NE(points[0]["reason"].get<std::string>().find("--timeout"), std::string::npos) << points[0].dump();
  // The walk cleaned up: no run directory, no staging left behind.
  EXPECT_FALSE(fs::exists(out / "points" / points[0]["point"].get<std::string>() / "summary.json"));
  fs::remove_all(out);
}

TEST(StudyCommand, SlurmDryRunWritesAndPrintsTheJobArrayAndSubmitsNothing) {
  const fs::path out = tempDir("slurmdry");
  const auto r = study("--grid gait.step_length=0.25,0.3 --grid body.height=1.65,1.85 --backend slurm --dry-run "
                       "--jobs 3 --points-per-task 3 --sbatch=--partition=short --timeout 60 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string script = slurp(out / "slurm" / "array.sbatch");
  EXPECT_NE(r.output.find(script), std::string::npos) << r.output;
  // Four points in tasks of three: two tasks, three of them at once.
  EXPECT_NE(script.find("#SBATCH --array=0-1%3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos) << script;
  EXPECT_NE(script.find("timeout --kill-after=10 60"), std::string::npos) << script;
  const std::string points = slurp(out / "slurm" / "points.tsv");
  EXPECT_EQ(std::count(points.begin(), points.end(), '\n'), 4) << points;
  EXPECT_FALSE(fs::exists(out / "study.csv"));
  fs::remove_all(out);
}

TEST(StudyCommand, ABadSbatchOptionExits2AndWritesNothing) {
  const fs::path out = tempDir("slurmbad");
  const auto r = study("--grid gait.step_length=0.25 --backend slurm --sbatch=partition=short --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--sbatch 'partition=short'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
