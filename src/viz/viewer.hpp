// The live viewer (armswing_view): a GLFW window in which MuJoCo's renderer shows one walk as it
// is simulated, in real time. Keys switch the stance foot's vertical moment between free and zero
// mid-walk, pause, slow down and restart; MuJoCo figures scroll the stance foot's vertical moment
// (N m) and both shoulder flexion angles (deg) against simulation time (s).
#pragma once

#include <string>
#include <vector>

#include "experiment/config.hpp"

namespace armswing::viz {

// A PNG of the whole window to save once the walk's simulation time reaches at_s (s).
struct ScreenshotRequest {
  // PNG to write (through PATH.partial).
  std::string path;
  // Simulation time, s; a walk that ends earlier is captured when it ends.
  double at_s = 0.0;
};

// A key press the viewer acts on once the walk's simulation time reaches at_s (s): scripted
// sessions and tests.
struct ScriptedKey {
  // Simulation time, s.
  double at_s = 0.0;
  // GLFW key code (keyFromName).
  int glfw_key = 0;
};

// Settings of the live viewer.
struct ViewerOptions {
  // Window size, screen pixels.
  int width = 1280, height = 720;
  // Screenshots to take, any order; the viewer closes (exit 0) after the last one.
  std::vector<ScreenshotRequest> screenshots;
  // Key presses to simulate, any order.
  std::vector<ScriptedKey> keys;
  // Close after this much wall-clock time, s (0: never).
  double timeout_s = 0.0;
};

// The GLFW key code of a key name: a letter, "space", "esc"; InputError listing the names otherwise.
int keyFromName(const std::string& name);

// The viewer's keys, one "KEY  action" line each (for --help).
std::string viewerKeysHelp();

// Opens the window (RenderError naming the fix when there is no display or no OpenGL), plans
// `config`'s walk (ConfigError / MujocoError from WalkSession) and shows it in real time until
// the window is closed (Esc, Q, the close button), the last screenshot is saved, or the timeout.
// Returns the exit status: 0, or 1 when the timeout came before every screenshot was saved.
int runViewer(const experiment::Config& config, const ViewerOptions& options);

}  // namespace armswing::viz
