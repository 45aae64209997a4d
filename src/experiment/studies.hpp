// The paper's study built from many walks: `reproduce` (its four runs and its claims put to the
// test), run with runBatch. (`sweep`, one key over a list of values, is a one-grid study: study.hpp.)
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace armswing::experiment {

// Runs static and dynamic walks (configs `config_dir`/static.yaml and dynamic.yaml), each with the
// stance-foot moment `free` and `zero`, into `out_dir`/<gait>_<condition>/, and writes
// `out_dir`/comparison.json. Returns the comparison. Throws ConfigError before any walk for bad
// configs.
nlohmann::json reproduce(const std::string& config_dir, const std::string& out_dir, int parallel, bool progress);

// Number of claims of the comparison that fail.
int failedClaims(const nlohmann::json& comparison);

// The comparison's claims as a readable table (one line per claim, PASS/FAIL and the figures).
std::string claimsTable(const nlohmann::json& comparison);

}  // namespace armswing::experiment
