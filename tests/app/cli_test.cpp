// The command line as a user meets it: bad input stops with exit status 2 and a message naming
// the key, the value and what is allowed, and leaves nothing in --out; a bug stops with 3;
// `armswing model` writes a model MuJoCo loads.
#include "cli/cli_parse.hpp"

#include <gtest/gtest.h>

#include "../support/run_armswing.hpp"
#include <mujoco/mujoco.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
namespace cli = armswing::cli;
namespace experiment = armswing::experiment;

// Output (stdout + stderr) and exit status of `armswing <args>`.
using Result = armswing::test::CommandResult;
Result run(const std::string& args) { return armswing::test::runArmswing(args); }

fs::path tempOut(const std::string& name) {
  return fs::temp_directory_path() / ("armswing_cli_" + name + "_" + std::to_string(::getpid()));
}

std::string preset(const std::string& name) { return std::string(ARMSWING_SOURCE_DIR) + "/configs/" + name + ".yaml"; }

// Runs `walk` with one bad override; expects exit 2, the key/value/allowed text, no --out.
void expectRejected(const std::string& set, const std::vector<std::string>& expected_text) {
  const fs::path out = tempOut("bad");
  const Result r = run("walk --config " + preset("static") + " --set " + set + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  for (const std::string& text : expected_text) EXPECT_NE(r.output.find(text), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // No staging directory left beside it either.
  std::string staging_prefix = out.filename().string();
  staging_prefix.insert(0, 1, '.');
  for (const auto& entry : fs::directory_iterator(out.parent_path())) {
    EXPECT_NE(entry.path().filename().string().rfind(staging_prefix, 0), 0u);
  }
}

// Runs armswing with `args`; expects exit 2 and `text` in the output, which it returns.
std::string expectBadInput(const std::string& args, const std::string& text) {
  const Result r = run(args);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(text), std::string::npos) << "'" << text << "' not in: " << r.output;
  return r.output;
}

TEST(Cli, UnknownKeyGetsDidYouMean) { expectRejected("gait.stpes=8", {"gait.stpes", "did you mean 'gait.steps'"}); }

TEST(Cli, WrongTypeNamesKeyValueAndType) { expectRejected("gait.steps=eight", {"gait.steps", "'eight'", "integer"}); }

TEST(Cli, OutOfRangeNamesTheRange) {
  expectRejected("ground.friction=-1", {"ground.friction", "'-1'", "allowed"});
  expectRejected("gait.half_period=50", {"gait.half_period", "'50'", "10"});
}

TEST(Cli, PushAfterTheWalkNamesTheWalkEnd) {
  expectRejected("perturb.force=50 --set perturb.time=100", {"perturb.time", "'100'", "ends at 20.300 s"});
}

TEST(Cli, BadChoiceListsTheChoices) { expectRejected("gait.type=running", {"gait.type", "static", "dynamic"}); }

TEST(Cli, MissingConfigFileIsBadInput) {
  const Result r = run("walk --config /nonexistent/armswing.yaml --out " + tempOut("nofile").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/armswing.yaml"), std::string::npos) << r.output;
}

TEST(Cli, UnknownOptionIsBadInput) {
  const Result r = run("walk --frobnicate");
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST(Cli, HelpListsEveryDocumentedKey) {
  const Result r = run("walk --help");
  EXPECT_EQ(r.status, 0);
  for (const char* key : {"body.height", "body.mass", "body.sex", "gait.type", "gait.steps", "gait.step_length",
                          "gait.step_width", "gait.half_period", "gait.double_support_ratio", "gait.swing_height",
                          "ground.friction", "sim.timestep"}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
  }
}

TEST(Cli, UnwritableOutNamesThePathAndLeavesNothing) {
  // --out below a regular file: no directory can be made there, whoever runs the test.
  const fs::path file = tempOut("file");
  std::FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  const Result r = run("walk --config " + preset("dynamic") + " --set gait.steps=2 --out " + (file / "run").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("finished"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_regular_file(file));
  fs::remove(file);
}

TEST(Cli, ModelCommandWritesAModelMujocoLoads) {
  const fs::path xml = tempOut("model").replace_extension(".xml");
  const Result r = run("model --set body.height=1.80 --set body.sex=female --out " + xml.string());
  ASSERT_EQ(r.status, 0) << r.output;
  char error[1000] = "";
  mjModel* m = mj_loadXML(xml.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nu, 26);
  EXPECT_EQ(m->nv, 32);
  mj_deleteModel(m);
  fs::remove(xml);
  const Result bad = run("model --set body.height=3 --out " + xml.string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_FALSE(fs::exists(xml));
}

TEST(Cli, MujocoTestspeedStepsTheModel) {
  // MuJoCo's own tool (libmujoco-samples) loads and steps it.
  const std::string testspeed = "/usr/bin/mujoco-testspeed";
  if (!fs::exists(testspeed)) GTEST_SKIP() << testspeed << " not found (apt-get install libmujoco-samples)";
  const fs::path xml = tempOut("testspeed").replace_extension(".xml");
  const Result r = run("model --set body.height=1.80 --set body.sex=female --out " + xml.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::FILE* pipe = ::popen((testspeed + " " + xml.string() + " 200 1 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  EXPECT_EQ(::pclose(pipe), 0) << out;
  EXPECT_NE(out.find("Degrees of freedom   : 32"), std::string::npos) << out;
  fs::remove(xml);
}

TEST(Cli, ModelRefusesKeysOutsideBody) {
  const fs::path xml = tempOut("model_gait").replace_extension(".xml");
  const std::string output = expectBadInput("model --set body.height=1.80 --set gait.steps=3 --out " + xml.string(),
                                            "key 'gait.steps' does not shape the model");
  EXPECT_NE(output.find("`model` takes only body.* keys: body.height body.mass body.sex"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(xml));
}

TEST(Cli, ModelUnwritableOutGivesTheSystemsReason) {
  const fs::path xml = tempOut("no_such_dir") / "h.xml";
  const Result r = run("model --out " + xml.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + xml.string() + "': No such file or directory"), std::string::npos)
      << r.output;
}

TEST(Cli, SweepBadVaryValueNamesTheVary) {
  const fs::path out = tempOut("sweep");
  const std::string output =
      expectBadInput("sweep --config " + preset("static") + " --vary ground.friction=0.5,-2 --out " + out.string(),
                     "ground.friction: value '-2' (from --vary ground.friction) is out of range");
  EXPECT_EQ(output.find("--set"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, UnknownSubcommandIsNamedWithTheRealOnes) {
  const std::string output = expectBadInput(
      "run --config x.yaml", "unknown subcommand 'run'; allowed: walk, model, reproduce, report, sweep, view, columns");
  EXPECT_EQ(output.find("A subcommand is required"), std::string::npos) << output;
  expectBadInput("wlak", "unknown subcommand 'wlak' (did you mean 'walk'?)");
}

TEST(Cli, UnknownOptionGetsDidYouMean) {
  expectBadInput("walk --conf x.yaml", "'--conf' is not an option of `armswing walk` (did you mean '--config'?)");
  expectBadInput("sweep --vary gait.steps=3 --jbos=2",
                 "'--jbos' is not an option of `armswing sweep` (did you mean '--jobs'?)");
  // Far from every option: the subcommand's options are listed.
  expectBadInput("model --frobnicate",
                 "'--frobnicate' is not an option of `armswing model`; allowed: --help -h --set --out");
}

TEST(Cli, HelpNamesTheExitStatuses) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 bad input"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 internal error (a bug, not your input"), std::string::npos) << r.output;
}

// Exit status and stderr of cli::runCommand running `command`.
Result runCaught(const std::function<int()>& command) {
  testing::internal::CaptureStderr();
  const int status = cli::runCommand("armswing", command);
  return {testing::internal::GetCapturedStderr(), status};
}

TEST(Cli, LogicErrorIsAnInternalErrorNotBadInput) {
  const Result bug = runCaught([]() -> int { throw std::logic_error("no joint elbow_x"); });
  EXPECT_EQ(bug.status, cli::kExitInternalError);
  EXPECT_EQ(bug.status, 3);
  EXPECT_EQ(bug.output, "armswing: internal error (a bug, not your input): no joint elbow_x\n");
  EXPECT_EQ(runCaught([]() -> int { throw std::out_of_range("vector::at"); }).status, 3);
  // std::invalid_argument is a std::logic_error too, but it is bad input.
  const Result bad = runCaught([]() -> int { throw std::invalid_argument("--jobs -1"); });
  EXPECT_EQ(bad.status, cli::kExitBadInput);
  EXPECT_EQ(bad.output, "armswing: bad input: --jobs -1\n");
  EXPECT_EQ(runCaught([]() -> int { throw experiment::ConfigError("gait.steps"); }).status, 2);
  EXPECT_EQ(runCaught([]() -> int { throw std::runtime_error("cannot write"); }).status, 1);
  EXPECT_EQ(runCaught([]() -> int { throw experiment::Interrupted(); }).status, 130);
  EXPECT_EQ(runCaught([] { return 1; }).status, 1);
  EXPECT_EQ(runCaught([] { return 0; }).output, "");
}

}  // namespace
