// libFuzzer target for the config loader: the input is YAML text, optionally followed by a line
// "#--set" and one `key=value` override per line. parseConfig (and applyOverride) must either
// return a Config that is valid and survives toYaml unchanged, or throw ConfigError; anything
// else is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "experiment/config.hpp"

namespace {

using armswing::experiment::Config;
using armswing::experiment::ConfigError;

// The line that separates the YAML text from the overrides (a YAML comment, so seeds stay YAML).
const std::string kSetMarker = "\n#--set\n";

// One fuzz input split into YAML text and `--set` overrides.
struct Input {
  // Everything before the marker.
  std::string yaml;
  // The lines after the marker, one override each.
  std::vector<std::string> overrides;
};

// Splits raw fuzzer bytes at the first marker; the rest is cut at every newline, and empty lines
// (such as the end of the last line) are no overrides.
Input splitInput(const std::string& bytes) {
  const auto marker = bytes.find(kSetMarker);
  if (marker == std::string::npos) return {bytes, {}};
  Input input{bytes.substr(0, marker), {}};
  std::size_t start = marker + kSetMarker.size();
  while (start < bytes.size()) {
    const auto end = std::min(bytes.find('\n', start), bytes.size());
    if (end > start) input.overrides.push_back(bytes.substr(start, end - start));
    start = end + 1;
  }
  return input;
}

// Reports a broken property with the text involved and stops the run (libFuzzer saves the input).
[[noreturn]] void fail(const char* what, const std::string& text) {
  std::fprintf(stderr, "config_fuzz: %s\n--- input ---\n%s\n-------------\n", what, text.c_str());
  std::abort();
}

// Checks the properties every accepted config has: valid in code, and exact YAML round trip.
void checkAccepted(const Config& config) {
  try {
    armswing::experiment::validateConfig(config);
  } catch (const ConfigError& e) {
    fail(e.what(), armswing::experiment::toYaml(config));
  }
  const std::string yaml = armswing::experiment::toYaml(config);
  Config back;
  try {
    back = armswing::experiment::parseConfig(yaml, "round-trip", {});
  } catch (const ConfigError& e) {
    fail(e.what(), yaml);
  }
  if (!(back == config)) fail("toYaml output reads back as a different config", yaml);
  if (armswing::experiment::toYaml(back) != yaml) fail("toYaml is not stable", yaml);
}

// Applies the overrides once more, one by one, with applyOverride: each either gives a config
// with the same properties or throws ConfigError and leaves the config as it was.
void checkApplyOverride(Config config, const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    const Config before = config;
    try {
      armswing::experiment::applyOverride(config, o);
    } catch (const ConfigError&) {
      if (!(config == before)) fail("a failing applyOverride changed the config", o);
      continue;
    }
    checkAccepted(config);
  }
}

}  // namespace

// libFuzzer entry point: one input per call; exceptions other than ConfigError escape (a crash).
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Input input = splitInput(std::string(reinterpret_cast<const char*>(data), size));
  Config config;
  try {
    config = armswing::experiment::parseConfig(input.yaml, "fuzz.yaml", input.overrides);
  } catch (const ConfigError&) {
    return 0;
  }
  checkAccepted(config);
  checkApplyOverride(config, input.overrides);
  return 0;
}
