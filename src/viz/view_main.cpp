// The armswing_view command line: one walk live in a window, in real time (`armswing view`
// forwards here). Headless (tests, screenshots): under xvfb-run.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/cli_parse.hpp"
#include "experiment/config.hpp"
#include "sim/mujoco_support.hpp"
#include "viz/errors.hpp"
#include "viz/replay.hpp"
#include "viz/viewer.hpp"

using namespace armswing;

namespace {


// "SECONDS:KEY" → a scripted key; InputError otherwise.
viz::ScriptedKey parsePress(const std::string& spec) {
  const size_t colon = spec.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
    throw viz::InputError("--press: '" + spec + "' is not SECONDS:KEY (e.g. 4.5:m)");
  }
  char* end = nullptr;
  const std::string t = spec.substr(0, colon);
  const double at = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !(at >= 0.0)) {
    throw viz::InputError("--press: '" + t + "' in '" + spec + "' is not a time >= 0 s");
  }
  return viz::ScriptedKey{at, viz::keyFromName(spec.substr(colon + 1))};
}

}  // namespace

int main(int argc, char** argv) {
  sim::installMujocoHandlers();
  CLI::App app{"armswing view: one walk live in a window (MuJoCo's renderer), simulated in real time. Switch the "
               "stance foot's vertical moment between free and zero mid-walk and watch the arms.\n"
               "Headless: xvfb-run -a -s \"-screen 0 1920x1080x24\" armswing_view --screenshot walk.png --at 5"};
  std::string config_path, replay_dir;
  std::vector<std::string> sets, shots, presses;
  std::vector<double> at;
  viz::ViewerOptions options;
  app.add_option("--config", config_path, "YAML config file (e.g. configs/dynamic.yaml; default: built-in defaults)");
  app.add_option("--set", sets, "Override a config key: key=value (repeatable)");
  app.add_option("--replay", replay_dir, "Play a run directory back (qpos.csv, timeseries.csv) instead of walking live")
      ->check(CLI::ExistingDirectory)
      ->excludes("--config")
      ->excludes("--set");
  app.add_option("--width", options.width, "Window width, screen pixels")->capture_default_str()->check(CLI::Range(480, 8192));
  app.add_option("--height", options.height, "Window height, screen pixels")
      ->capture_default_str()
      ->check(CLI::Range(320, 8192));
  app.add_option("--screenshot", shots, "Save the window as this PNG at the matching --at time, then (after the last) "
                                        "exit 0 (repeatable)");
  app.add_option("--at", at, "Simulation time of each --screenshot, s (repeatable, one per --screenshot)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--press", presses, "Act on a key at a simulation time: SECONDS:KEY, e.g. 4:m (repeatable)");
  app.add_option("--timeout", options.timeout_s, "Close after this many wall-clock seconds (0: never); exit 1 if a "
                                                 "screenshot is still to be taken")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.footer("\n" + viz::viewerKeysHelp() + "\n" + viz::replayKeysHelp() + "\nPlots: the stance foot's vertical moment m_z (measured, and as the "
             "controller predicts it; in double support the more loaded foot) and both shoulder flexion angles, "
             "against simulation time.\nExit status: 0 ok, 1 no display / OpenGL / screenshot timeout, 2 bad input, 3 internal "
             "error (a bug).");

  if (const auto status = armswing::cli::parseCommandLine(app, argc, argv)) return *status;

  return armswing::cli::runCommand("armswing_view", [&] {
    if (shots.size() != at.size()) {
      throw viz::InputError("give one --at SECONDS per --screenshot FILE (" + std::to_string(shots.size()) +
                            " screenshots, " + std::to_string(at.size()) + " times)");
    }
    for (size_t i = 0; i < shots.size(); ++i) options.screenshots.push_back({shots[i], at[i]});
    if (!replay_dir.empty() && !presses.empty()) throw viz::InputError("--press is for a live walk, not --replay");
    if (!replay_dir.empty()) return viz::runReplay(replay_dir, options);
    for (const std::string& p : presses) options.keys.push_back(parsePress(p));
    const experiment::Config config = experiment::loadConfig(config_path, sets);
    return viz::runViewer(config, options);
  });
}
