// The points of a study (`armswing study`): grids of listed values multiplied in the order given,
// crossed with samples drawn reproducibly from a seed, each with an id that sorts in point order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace armswing::experiment {

// One varied key over a list of values (`--grid key=v1,v2,...`).
struct GridAxis {
  // Dotted config key, e.g. "gait.step_length".
  std::string key;
  // Its values as typed (each becomes `key=value` of a point).
  std::vector<std::string> values;
};

// One sampled key (`--sample key=normal:MEAN:SD` or `key=uniform:LO:HI`).
struct SampleAxis {
  // Dotted config key.
  std::string key;
  // True for a normal distribution (a = mean, b = standard deviation > 0); false for uniform on [a, b), a < b.
  bool normal = true;
  // The distribution's two parameters, in the key's unit.
  double a = 0.0, b = 0.0;
};

// One point of a study.
struct StudyPoint {
  // Directory name, "<zero-padded index>_<key>=<value>_...", sorting in point order.
  std::string id;
  // The varied keys (grids, then samples) and their values, in the order given.
  std::vector<std::pair<std::string, std::string>> values;
};

// `key=value` as a directory name: path separators and spaces become '_'.
std::string keyValueName(const std::string& key, const std::string& value);

// Parses `key=v1,v2,...` given to `option` ("--grid", "--vary"); throws ConfigError naming the
// option and the text when there is no key, no '=' or an empty value.
GridAxis parseGridAxis(const std::string& text, const std::string& option);

// Parses `key=normal:MEAN:SD` or `key=uniform:LO:HI`; throws ConfigError naming the text and what
// is allowed (SD > 0, LO < HI, finite numbers).
SampleAxis parseSampleAxis(const std::string& text);

// The draws of `samples` samples (each one value per axis, in axis order) from std::mt19937_64
// seeded with `seed`, through transforms of the raw 64-bit output that every standard library
// gives alike (53-bit uniform doubles; Box-Muller for the normal). Values are formatted "%.6g",
// the text the walks are given. Row j is sample j.
std::vector<std::vector<std::string>> drawSamples(const std::vector<SampleAxis>& axes, int samples, std::uint64_t seed);

// The points: the cartesian product of the grids (the first grid varies slowest), each crossed with
// every sample (samples vary fastest); only grids or only samples give those alone. Throws
// ConfigError when a key is varied twice, or when there is nothing to vary.
std::vector<StudyPoint> studyPoints(const std::vector<GridAxis>& grids, const std::vector<SampleAxis>& sample_axes,
                                    int samples, std::uint64_t seed);

}  // namespace armswing::experiment
