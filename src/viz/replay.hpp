// `armswing view --replay RUN_DIR`: a run directory played back in a window from its qpos.csv,
// with the live viewer's plots (the stance foot's vertical moment, both shoulder flexions, from
// timeseries.csv), pause, speed, scrubbing and the camera presets.
#pragma once

#include <string>

#include "viz/viewer.hpp"

namespace armswing::viz {

// The replay's keys, one "KEY  action" line each (for --help).
std::string replayKeysHelp();

// Opens the window (RenderError naming the fix when there is no display), loads the run
// (InputError naming the file) and plays it until the window is closed (Esc, Q) or the last
// screenshot is saved. With screenshots the replay jumps to each requested time in turn instead
// of playing in real time. Returns the exit status: 0, or 1 when the timeout came first.
int runReplay(const std::string& run_dir, const ViewerOptions& options);

}  // namespace armswing::viz
