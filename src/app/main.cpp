// The armswing command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <unistd.h>

#include "experiment/config.hpp"
#include "experiment/run_walk.hpp"
#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

using namespace armswing;

namespace {

// Exit status for bad input (config or command line).
constexpr int kExitBadInput = 2;

// `armswing walk`: one walk from a config.
int cmdWalk(const std::string& config_path, const std::vector<std::string>& sets, const std::string& out_dir) {
  const experiment::Config config = experiment::loadConfig(config_path, sets);
  const bool tty = ::isatty(STDERR_FILENO);
  const experiment::RunSummary s = experiment::runWalk(config, out_dir, tty);
  std::printf("%s: %s%s%s\n", out_dir.c_str(), s.status.c_str(), s.reason.empty() ? "" : " — ", s.reason.c_str());
  std::printf("  steps %d/%d, distance %.3f m (planned %.3f m), sim %.2f s in %.2f s wall\n", s.steps_completed,
              s.steps_planned, s.distance, s.planned_distance, s.sim_time, s.wall_time);
  std::printf("  RMS error: COM %.2f mm, swing foot %.2f mm, pelvis %.3f°, chest %.3f°, head %.3f°\n",
              1e3 * s.rms_com, 1e3 * s.rms_swing_foot, s.rms_pelvis_ori, s.rms_chest_ori, s.rms_head_ori);
  return s.status == "finished" ? 0 : 1;
}

// `armswing model`: write the human MJCF.
int cmdModel(const std::vector<std::string>& sets, const std::string& out_path) {
  const experiment::Config config = experiment::loadConfig("", sets);
  const model::HumanModel human = model::buildHumanModel(config.body);
  sim::loadModelFromString(human.mjcf);  // MuJoCo must accept it before it is written
  const std::string tmp = out_path + ".partial";
  {
    std::ofstream f(tmp);
    f << human.mjcf;
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write '" + out_path + "'");
    }
  }
  if (std::rename(tmp.c_str(), out_path.c_str()) != 0) throw std::runtime_error("cannot write '" + out_path + "'");
  std::printf("%s: %s %.2f m %.1f kg, %zu actuated joints\n", out_path.c_str(),
              std::string(model::toString(config.body.sex)).c_str(), config.body.height_m, config.body.mass_kg,
              human.joints.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  sim::installMujocoHandlers();
  CLI::App app{"armswing: whole-body controlled human walking in MuJoCo, and where arm swing comes from "
               "(Park 2008)"};
  app.require_subcommand(1);

  const std::string keys_help = "\nConfig keys (YAML nested maps, or --set key=value):\n" + experiment::configKeysHelp();

  std::string config_path, out_dir = "runs/walk", model_out = "human.xml";
  std::vector<std::string> sets;
  CLI::App* walk = app.add_subcommand("walk", "Simulate one walk and write a run directory");
  walk->add_option("--config", config_path, "YAML config file (e.g. configs/static.yaml)")->check(CLI::ExistingFile);
  walk->add_option("--set", sets, "Override a config key: key=value (repeatable)");
  walk->add_option("--out", out_dir, "Run directory to write (timeseries.csv, summary.json, config.yaml)")
      ->capture_default_str();
  walk->footer(keys_help);

  CLI::App* mdl = app.add_subcommand("model", "Write the human model as MJCF (loads in mujoco-simulate)");
  mdl->add_option("--set", sets, "Override a body key: body.height=1.8, body.mass=80, body.sex=female");
  mdl->add_option("--out", model_out, "MJCF file to write")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (*walk) return cmdWalk(config_path, sets, out_dir);
    if (*mdl) return cmdModel(sets, model_out);
  } catch (const experiment::ConfigError& e) {
    std::fprintf(stderr, "armswing: config error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "armswing: bad input: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "armswing: %s\n", e.what());
    return 1;
  }
  return 0;
}
