// The columns of timeseries.csv as data: one table of (name, unit, meaning, how a tick prints).
// The CSV header and rows, `armswing columns` and the README's column table all come from it.
#pragma once

#include <cstdio>
#include <span>
#include <string>

#include "experiment/csv_row.hpp"
#include "experiment/walk_session.hpp"

namespace armswing::experiment {

// One column of timeseries.csv.
struct LogColumn {
  // CSV header name, e.g. "com_x".
  const char* name;
  // SI unit ("m", "deg", "N·m", …; "–" for labels and counts).
  const char* unit;
  // What it is, in words, with its frame.
  const char* meaning;
  // Decimals printed; 0 prints an integer.
  int decimals;
  // The column's value at a tick (unused for a text column).
  double (*value)(const TickRecord&);
  // For a text column, its text at a tick; null otherwise.
  const char* (*text)(const TickRecord&) = nullptr;
};

// Every column, in file order.
std::span<const LogColumn> logColumns();

// Writes the header line of timeseries.csv.
void writeLogHeader(std::FILE* f);

// Writes one row of timeseries.csv for a tick, built in `row` (its buffer is reused).
void writeLogRow(std::FILE* f, const TickRecord& r, CsvRow& row);

// The columns as a Markdown table (name | unit | meaning), one line per column.
std::string logColumnsMarkdown();

}  // namespace armswing::experiment
