// The one column table of timeseries.csv: the header a walk writes and
// the columns plots.py requires all come from (or are checked against) it.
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
