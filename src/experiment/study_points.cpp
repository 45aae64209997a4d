#include "experiment/study_points.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>

#include "experiment/config.hpp"

namespace armswing::experiment {

namespace {

// A finite number parsed from the whole of `text`; false when it is not one.
bool parseFinite(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// A uniform double in [0, 1) from the top 53 bits of one raw draw.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A standard normal draw by Box-Muller (the cosine branch) from two raw draws; u1 in (0, 1].
double standardNormal(std::mt19937_64& rng) {
  const double u1 = static_cast<double>((rng() >> 11) + 1) * 0x1.0p-53;
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

std::string keyValueName(const std::string& key, const std::string& value) {
  std::string name = key + "=" + value;
  for (char& ch : name) {
    if (ch == '/' || ch == ' ') ch = '_';
  }
  return name;
}

GridAxis parseGridAxis(const std::string& text, const std::string& option) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(option + ": value '" + text + "' has no '='; allowed: key=v1,v2,... e.g. ground.friction=0.2,0.5,1");
  }
  GridAxis axis{text.substr(0, eq), {}};
  const std::string rest = text.substr(eq + 1);
  std::stringstream ss(rest);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) throw ConfigError(option + " " + axis.key + ": empty value in '" + rest + "'");
    axis.values.push_back(item);
  }
  if (axis.values.empty()) throw ConfigError(option + " " + axis.key + ": no values given; allowed: key=v1,v2,...");
  return axis;
}

SampleAxis parseSampleAxis(const std::string& text) {
  const std::string allowed = "; allowed: key=normal:MEAN:SD (SD > 0) or key=uniform:LO:HI (LO < HI)";
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--sample: value '" + text + "' has no key" + allowed);
  SampleAxis axis{text.substr(0, eq), true, 0.0, 0.0};
  std::vector<std::string> parts;
  std::stringstream ss(text.substr(eq + 1));
  for (std::string item; std::getline(ss, item, ':');) parts.push_back(item);
  if (parts.size() != 3 || (parts[0] != "normal" && parts[0] != "uniform")) {
    throw ConfigError("--sample " + axis.key + ": '" + text.substr(eq + 1) + "' is not a distribution" + allowed);
  }
  axis.normal = parts[0] == "normal";
  if (!parseFinite(parts[1], axis.a) || !parseFinite(parts[2], axis.b)) {
    throw ConfigError("--sample " + axis.key + ": '" + text.substr(eq + 1) + "' has a parameter that is not a finite number" +
                      allowed);
  }
  if (axis.normal ? !(axis.b > 0.0) : !(axis.a < axis.b)) {
    throw ConfigError("--sample " + axis.key + ": '" + text.substr(eq + 1) + "' " +
                      (axis.normal ? "has SD <= 0" : "has LO >= HI") + allowed);
  }
  return axis;
}

std::vector<std::vector<std::string>> drawSamples(const std::vector<SampleAxis>& axes, int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::string>> rows;
  for (int j = 0; j < samples; ++j) {
    std::vector<std::string> row;
    for (const SampleAxis& axis : axes) {
      const double x = axis.normal ? axis.a + axis.b * standardNormal(rng) : axis.a + (axis.b - axis.a) * uniform01(rng);
      char text[32];
      std::snprintf(text, sizeof text, "%.6g", x);
      row.push_back(text);
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<StudyPoint> studyPoints(const std::vector<GridAxis>& grids, const std::vector<SampleAxis>& sample_axes,
                                    int samples, std::uint64_t seed) {
  std::set<std::string> keys;
  for (const GridAxis& g : grids) {
    if (!keys.insert(g.key).second) throw ConfigError("--grid " + g.key + ": the key is varied twice; allowed: each key once");
  }
  for (const SampleAxis& s : sample_axes) {
    if (!keys.insert(s.key).second) throw ConfigError("--sample " + s.key + ": the key is varied twice; allowed: each key once");
  }
  if (keys.empty()) throw ConfigError("study: nothing varies; allowed: at least one --grid key=v1,... or --sample");
  if (!sample_axes.empty() && samples < 1) {
    throw ConfigError("--samples: value '" + std::to_string(samples) + "' with --sample; allowed: an integer >= 1");
  }
  // The grid's points as value lists, first grid slowest.
  std::vector<std::vector<std::pair<std::string, std::string>>> grid_points = {{}};
  for (const GridAxis& g : grids) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : grid_points) {
      for (const std::string& v : g.values) {
        next.push_back(p);
        next.back().emplace_back(g.key, v);
      }
    }
    grid_points = next;
  }
  const std::vector<std::vector<std::string>> draws =
      sample_axes.empty() ? std::vector<std::vector<std::string>>{{}} : drawSamples(sample_axes, samples, seed);
  std::vector<StudyPoint> points;
  for (const auto& g : grid_points) {
    for (const auto& draw : draws) {
      StudyPoint p{"", g};
      for (size_t k = 0; k < sample_axes.size(); ++k) p.values.emplace_back(sample_axes[k].key, draw[k]);
      points.push_back(p);
    }
  }
  const int width = std::max<int>(4, static_cast<int>(std::to_string(points.size() - 1).size()));
  for (size_t i = 0; i < points.size(); ++i) {
    std::string index = std::to_string(i);
    points[i].id = std::string(width - index.size(), '0') + index;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "_" + a string here.
    for (const auto& [key, value] : points[i].values) {
      points[i].id += '_';
      points[i].id += keyValueName(key, value);
    }
  }
  return points;
}

}  // namespace armswing::experiment
