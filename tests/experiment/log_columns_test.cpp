// The one column table of timeseries.csv: the header a walk writes, the column tables of the README
// and docs/against_people.md and the columns plots.py requires all come from (or are checked against) it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "experiment/log_columns.hpp"

namespace armswing::experiment {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The names of the table, in order.
std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const LogColumn& c : logColumns()) out.push_back(c.name);
  return out;
}

TEST(LogColumns, NamesAreUniqueAndEveryColumnSaysItsUnitAndMeaning) {
  std::set<std::string> seen;
  for (const LogColumn& c : logColumns()) {
    EXPECT_TRUE(seen.insert(c.name).second) << c.name << " twice";
    EXPECT_GT(std::string(c.unit).size(), 0u) << c.name;
    EXPECT_GT(std::string(c.meaning).size(), 5u) << c.name;
    EXPECT_TRUE(c.text != nullptr || c.value != nullptr) << c.name;
  }
}

TEST(LogColumns, TheHeaderIsTheTable) {
  char buf[4096] = {};
  std::FILE* f = fmemopen(buf, sizeof buf - 1, "w");
  ASSERT_NE(f, nullptr);
  writeLogHeader(f);
  std::fclose(f);
  std::string expected;
  for (const std::string& n : names()) expected += (expected.empty() ? "" : ",") + n;
  EXPECT_EQ(std::string(buf), expected + "\n");
}

// The text of `doc` between its markers `begin` and `end` (a failure names the missing marker).
std::string between(const std::string& doc, const std::string& name, const std::string& begin, const std::string& end) {
  const size_t a = doc.find(begin), b = doc.find(end);
  EXPECT_NE(a, std::string::npos) << name << " lacks the marker " << begin;
  EXPECT_NE(b, std::string::npos) << name << " lacks the marker " << end;
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  return doc.substr(a + begin.size(), b - a - begin.size());
}

// The README's table holds the first columns of `armswing columns`, docs/against_people.md's the
// rest (the angular-momentum budget's, documented beside the measures they serve): together they
// are its output, header once, every row once and in order.
TEST(LogColumns, TheReadmeAndAgainstPeopleShowTheTable) {
  const std::string readme = between(slurp(std::string(ARMSWING_SOURCE_DIR) + "/README.md"), "README.md",
                                     "<!-- timeseries columns: the output of `armswing columns` -->\n",
                                     "<!-- end of timeseries columns -->");
  const std::string people =
      between(slurp(std::string(ARMSWING_SOURCE_DIR) + "/docs/against_people.md"), "docs/against_people.md",
              "<!-- timeseries columns, continued: the rest of `armswing columns` -->\n",
              "<!-- end of timeseries columns, continued -->");
  const std::string header = "| column | unit | meaning |\n|---|---|---|\n";
  ASSERT_EQ(people.substr(0, header.size()), header) << "docs/against_people.md's table starts with the header";
  EXPECT_EQ(readme + people.substr(header.size()), logColumnsMarkdown())
      << "README.md's column table followed by docs/against_people.md's differs from `armswing columns`: paste its "
         "output between the markers (the rows up to chest_yaw in the README, the header and the rest in "
         "docs/against_people.md)";
}

TEST(LogColumns, PlotsRequireOnlyColumnsOfTheTable) {
  const std::string plots = slurp(std::string(ARMSWING_SOURCE_DIR) + "/src/viz/plots.py");
  std::smatch list;
  ASSERT_TRUE(std::regex_search(plots, list, std::regex(R"(WALK_COLUMNS = \[([^\]]*)\])")));
  const std::vector<std::string> table = names();
  const std::string body = list[1].str();
  int required = 0;
  const std::regex quoted(R"xx("([a-z_0-9]+)")xx");
  for (std::sregex_iterator it(body.begin(), body.end(), quoted), stop; it != stop; ++it) {
    const std::string column = (*it)[1].str();
    EXPECT_NE(std::find(table.begin(), table.end(), column), table.end()) << "plots.py requires '" << column << "'";
    ++required;
  }
  EXPECT_GT(required, 10);
}

}  // namespace
}  // namespace armswing::experiment
