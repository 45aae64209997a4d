// CsvRow prints numbers byte for byte as printf's "%.*f" and "%d" do, so replacing fprintf in the
// walk's CSV writers leaves timeseries.csv, qpos.csv and torques.csv unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "experiment/csv_row.hpp"

namespace armswing::experiment {
namespace {

// The row CsvRow writes, read back from a temporary stream.
std::string written(CsvRow& row) {
  std::FILE* f = std::tmpfile();
  row.write(f);
  std::rewind(f);
  std::string out;
  for (int c; (c = std::fgetc(f)) != EOF;) out += static_cast<char>(c);
  std::fclose(f);
  return out;
}

// printf's "%.*f".
std::string printfFixed(double v, int decimals) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

TEST(CsvRow, NumbersMatchPrintfFixed) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 8);
  std::vector<double> values = {0.0, -0.0, 0.5, 1.5, 2.5, -0.00049, -0.0005, 0.00125, 0.0125, 1e-300, -1e-300,
                                123456789.123456789, 1e49, -1e49, 1e60, -1e300, 0.1, 0.7, 2.675};
  for (int i = 0; i < 3000; ++i) values.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  for (int decimals : {1, 2, 3, 4, 5, 6, 7}) {
    for (double v : values) {
      CsvRow row;
      row.number(v, decimals);
      ASSERT_EQ(written(row), printfFixed(v, decimals) + "\n") << "value " << v << ", decimals " << decimals;
    }
  }
}

TEST(CsvRow, NonFiniteNumbersMatchPrintf) {
  for (double v : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()}) {
    CsvRow row;
    row.number(v, 3);
    EXPECT_EQ(written(row), printfFixed(v, 3) + "\n") << v;
  }
}

TEST(CsvRow, FieldsAreCommaSeparatedAndTheBufferStartsAgain) {
  CsvRow row;
  row.text("");
  row.integer(-42);
  row.number(3.14159, 2);
  row.text("heel");
  EXPECT_EQ(written(row), ",-42,3.14,heel\n");
  row.clear();
  row.integer(7);
  EXPECT_EQ(written(row), "7\n");
}

}  // namespace
}  // namespace armswing::experiment
