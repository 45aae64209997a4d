// One CSV row built in memory and written with one call: numbers in fixed notation, byte for byte
// what printf's "%.*f" prints in the C locale (std::to_chars is specified as that conversion).
#pragma once

#include <charconv>
#include <cstdio>
#include <cstring>
#include <string>

namespace armswing::experiment {

// A CSV row under construction; its buffer is kept between rows, so a steady walk does not allocate.
class CsvRow {
 public:
  // Starts a new row (empties the buffer, keeps its capacity).
  void clear() {
    line_.clear();
    first_ = true;
  }

  // Appends `value` with `decimals` digits after the point ("%.*f"), after a comma unless first.
  void number(double value, int decimals) {
    separate();
    char buf[64];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    // A value too long for 64 characters (|value| ≥ 1e50) is printed by printf instead.
    if (r.ec == std::errc()) {
      line_.append(buf, static_cast<std::size_t>(r.ptr - buf));
    } else {
      line_ += fallback(value, decimals);
    }
  }

  // Appends the integer `value` ("%d"), after a comma unless first.
  void integer(int value) {
    separate();
    char buf[16];
    const char* end = std::to_chars(buf, buf + sizeof buf, value).ptr;
    line_.append(buf, static_cast<std::size_t>(end - buf));
  }

  // Appends `text` as it is, after a comma unless first.
  void text(const char* text) {
    separate();
    line_.append(text, std::strlen(text));
  }

  // Writes the row and a newline to `f` (a failed write shows in the stream's error state, which
  // the caller's fclose reports).
  void write(std::FILE* f) {
    line_ += '\n';
    std::fwrite(line_.data(), 1, line_.size(), f);
  }

 private:
  // A comma before every field but the first.
  void separate() {
    if (!first_) line_ += ',';
    first_ = false;
  }
  // printf's "%.*f" for values to_chars's buffer cannot hold.
  static std::string fallback(double value, int decimals) {
    const int n = std::snprintf(nullptr, 0, "%.*f", decimals, value);
    std::string s(static_cast<std::size_t>(n), '\0');
    std::snprintf(s.data(), s.size() + 1, "%.*f", decimals, value);
    return s;
  }

  // The row so far, without its newline; whether no field is in it yet.
  std::string line_;
  bool first_ = true;
};

}  // namespace armswing::experiment
