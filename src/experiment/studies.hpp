// The studies built from many walks: `reproduce` (the paper's four runs and its claims put to the
// test) and `sweep` (one key varied over a list of values). Both run their walks with runBatch.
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

// Runs one walk per value of `vary_key` (config `config_path` + `sets` + key=value) into
// `out_dir`/<key>=<value>/ and writes `out_dir`/sweep.csv and sweep.json (one row of metrics per
// value). Every point's config is validated before any walk runs. Returns the table.
nlohmann::json sweep(const std::string& config_path, const std::vector<std::string>& sets, const std::string& vary_key,
                     const std::vector<std::string>& values, const std::string& out_dir, int parallel, bool progress);

// Number of claims of the comparison that fail.
int failedClaims(const nlohmann::json& comparison);

// The comparison's claims as a readable table (one line per claim, PASS/FAIL and the figures).
std::string claimsTable(const nlohmann::json& comparison);

}  // namespace armswing::experiment
