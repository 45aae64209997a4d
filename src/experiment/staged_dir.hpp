// Output directories that are never half-written: everything goes into a staging directory beside
// the output, which is renamed into place when it is complete (run directories of `armswing walk`,
// the comparison of `armswing compare`).
#pragma once

#include <filesystem>
#include <string>

namespace armswing::experiment {

// A fresh staging directory beside `out_dir` (".NAME.partial-PID-I", NAME its last component);
// throws std::runtime_error when none can be created.
std::filesystem::path makeStaging(const std::filesystem::path& out_dir);

// Moves a finished staging directory to `out_dir`, replacing an earlier output there: an empty
// directory or one that holds `marker` (a file every such output has, e.g. "summary.json"). Anything
// else at `out_dir` is kept and std::runtime_error says it is not `what` (e.g. "an armswing run
// directory").
void publish(const std::filesystem::path& staging, const std::filesystem::path& out_dir, const std::string& marker,
             const std::string& what);

}  // namespace armswing::experiment
