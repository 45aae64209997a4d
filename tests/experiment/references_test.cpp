// The generated references in docs/ match the code: the config keys (docs/config.md) are the
// registry's, the timeseries columns and the joints (docs/outputs.md) are the column table's and
// the compiled model's; and the README stays short with its two Quick start commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "experiment/config.hpp"
#include "experiment/joint_reference.hpp"
#include "experiment/log_columns.hpp"

namespace armswing::experiment {
namespace {

// The whole of a file of the source tree.
std::string sourceFile(const std::string& relative) {
  std::ifstream f(std::string(ARMSWING_SOURCE_DIR) + "/" + relative);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The text between "<!-- NAME: ... -->\n" and "<!-- end of NAME -->" of `doc`.
std::string between(const std::string& doc, const std::string& name) {
  const size_t a = doc.find("<!-- " + name + ":");
  const size_t b = doc.find("<!-- end of " + name + " -->");
  if (a == std::string::npos || b == std::string::npos || b < a) return "(no markers for '" + name + "')";
  const size_t from = doc.find('\n', a) + 1;
  return doc.substr(from, b - from);
}

// The fix, said once.
constexpr const char* kRegenerate = "docs/ is out of date: run scripts/update_references.sh";

TEST(References, ConfigMdListsEveryKeyOfTheRegistry) {
  EXPECT_EQ(between(sourceFile("docs/config.md"), "config keys"), configKeysMarkdown()) << kRegenerate;
}

TEST(References, OutputsMdListsEveryColumnAndEveryJoint) {
  const std::string doc = sourceFile("docs/outputs.md");
  EXPECT_EQ(between(doc, "timeseries columns"), logColumnsMarkdown()) << kRegenerate;
  const std::string joints = jointReferenceMarkdown();
  EXPECT_EQ(between(doc, "joints"), joints) << kRegenerate;
  // Every one of the 26 hinges, each with its sign.
  EXPECT_EQ(std::count(joints.begin(), joints.end(), '\n'), 2 + 26) << joints;
  EXPECT_NE(joints.find("| `knee_l` | +y | -5 … 150 | 250 | flexion: the shank swings back |"), std::string::npos)
      << joints;
}

TEST(References, ReadmeIsShortAndKeepsTheTwoQuickStartCommands) {
  const std::string readme = sourceFile("README.md");
  EXPECT_LT(std::count(readme.begin(), readme.end(), '\n'), 250);
  EXPECT_NE(readme.find("bash scripts/run.sh"), std::string::npos);
  EXPECT_NE(readme.find("bash scripts/test.sh"), std::string::npos);
  EXPECT_NE(readme.find("## Running a study on a cluster"), std::string::npos);
}

}  // namespace
}  // namespace armswing::experiment
