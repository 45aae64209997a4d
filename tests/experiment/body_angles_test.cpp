// The body angles of the log (knee, ankle, foot pitch, shoulder abduction and rotation, elbow,
// pelvis and chest yaw) and the contact phase columns: each column is in the table with its unit,
// each angle's sign is the one its column states (one joint set in the default human, the child
// segment's direction checked), and a short walk logs them finite with the summary's extents (and
// its angular-momentum columns adding up, and the arms' block of the summary agreeing with them).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "experiment/body_angles.hpp"
#include "experiment/config.hpp"
#include "experiment/log_columns.hpp"
#include "experiment/run_walk.hpp"
#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {
namespace {

namespace fs = std::filesystem;

// The new columns and their units.
const std::map<std::string, std::string> kNewColumns = {
    {"contact_l", "–"},      {"contact_r", "–"},      {"knee_flex_l", "deg"},    {"knee_flex_r", "deg"},
    {"ankle_flex_l", "deg"}, {"ankle_flex_r", "deg"}, {"foot_l_pitch", "deg"},   {"foot_r_pitch", "deg"},
    {"shoulder_abd_l", "deg"}, {"shoulder_abd_r", "deg"}, {"shoulder_rot_l", "deg"}, {"shoulder_rot_r", "deg"},
    {"elbow_flex_l", "deg"}, {"elbow_flex_r", "deg"}, {"pelvis_yaw", "deg"},     {"chest_yaw", "deg"}};

TEST(BodyAngleColumns, AreInTheTableWithTheirUnits) {
  std::map<std::string, const LogColumn*> table;
  for (const LogColumn& c : logColumns()) table[c.name] = &c;
  for (const auto& [name, unit] : kNewColumns) {
    ASSERT_TRUE(table.count(name)) << name;
    EXPECT_EQ(std::string(table[name]->unit), unit) << name;
    EXPECT_EQ(table[name]->text != nullptr, unit == "–") << name << ": text columns are the contact phases";
  }
}

// The default human at its zero pose (upright, arms hanging, x forward, y left), a view of it
// and the probe; set() poses one joint and measures.
struct Posed {
  model::HumanModel human = model::buildHumanModel({});
  sim::ModelPtr m = (sim::installMujocoHandlers(), sim::loadModelFromString(human.mjcf));
  sim::DataPtr d{mj_makeData(m.get())};
  robot::RobotView view{m.get()};
  BodyAngleProbe probe{m.get()};
  BodyAngles a{};

  // Zero pose, then `joint` at q rad (and `joint2` at q2); the view updated and the angles measured.
  void set(const char* joint, double q, const char* joint2 = nullptr, double q2 = 0.0) {
    mj_resetData(m.get(), d.get());
    d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, joint)]] = q;
    if (joint2) d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, joint2)]] = q2;
    view.update(d->qpos, d->qvel);
    probe.measure(view, a);
  }
  // A body's or a site's W position in the view.
  Eigen::Vector3d body(const char* name) const { return view.p_W_body(mj_name2id(m.get(), mjOBJ_BODY, name)); }
  Eigen::Vector3d site(const char* name) const {
    return Eigen::Map<const Eigen::Vector3d>(view.data()->site_xpos + 3 * mj_name2id(m.get(), mjOBJ_SITE, name));
  }
};

TEST(BodyAngleSigns, KneeFlexionTakesTheShankBack) {
  Posed p;
  p.set("knee_l", 0.0);
  const Eigen::Vector3d foot_l0 = p.body("foot_l"), foot_r0 = p.body("foot_r");
  p.set("knee_l", 0.4);
  EXPECT_NEAR(p.a[kKneeFlexL], 0.4, 1e-12);
  EXPECT_LT(p.body("foot_l").x(), foot_l0.x() - 0.1);
  p.set("knee_r", 0.4);
  EXPECT_NEAR(p.a[kKneeFlexR], 0.4, 1e-12);
  EXPECT_LT(p.body("foot_r").x(), foot_r0.x() - 0.1);
}

TEST(BodyAngleSigns, DorsiflexionAndFootPitchAreToeUp) {
  Posed p;
  for (const auto& [joint, toe, heel, ankle, pitch] :
       {std::tuple{"ankle_flex_l", "toe_l", "heel_l", kAnkleFlexL, kFootPitchL},
        std::tuple{"ankle_flex_r", "toe_r", "heel_r", kAnkleFlexR, kFootPitchR}}) {
    p.set(joint, 0.0);
    EXPECT_NEAR(p.a[pitch], 0.0, 1e-12) << "flat foot at the zero pose";
    p.set(joint, 0.3);
    EXPECT_NEAR(p.a[ankle], 0.3, 1e-12) << joint;
    EXPECT_NEAR(p.a[pitch], 0.3, 1e-9) << joint << ": the sole turns with the ankle";
    EXPECT_GT(p.site(toe).z(), p.site(heel).z() + 0.05) << joint << ": toe up";
  }
  // The pitch is the sole's to the floor: a flexed hip tilts the whole leg, toe up.
  p.set("hip_flex_l", 0.3);
  EXPECT_NEAR(p.a[kFootPitchL], 0.3, 1e-9);
  EXPECT_NEAR(p.a[kAnkleFlexL], 0.0, 1e-12);
  p.set("hip_flex_r", 0.3, "knee_r", 0.3);
  EXPECT_NEAR(p.a[kFootPitchR], 0.0, 1e-9) << "hip flexion undone by knee flexion: the sole is flat";
}

TEST(BodyAngleSigns, AbductionTakesTheArmAwayFromTheSide) {
  Posed p;
  p.set("shoulder_add_l", 0.0);
  const double yl = p.body("hand_l").y(), yr = p.body("hand_r").y();
  p.set("shoulder_add_l", -0.3);
  EXPECT_NEAR(p.a[kShoulderAbdL], 0.3, 1e-12);
  EXPECT_GT(p.body("hand_l").y(), yl + 0.1) << "left hand goes left";
  p.set("shoulder_add_r", -0.3);
  EXPECT_NEAR(p.a[kShoulderAbdR], 0.3, 1e-12);
  EXPECT_LT(p.body("hand_r").y(), yr - 0.1) << "right hand goes right";
}

TEST(BodyAngleSigns, InternalRotationBringsTheFlexedForearmToTheBelly) {
  Posed p;
  p.set("elbow_l", 1.5);
  const double yl = p.body("hand_l").y();
  p.set("elbow_l", 1.5, "shoulder_rot_l", 0.3);
  EXPECT_NEAR(p.a[kShoulderRotL], 0.3, 1e-12);
  EXPECT_LT(p.body("hand_l").y(), yl - 0.05);
  p.set("elbow_r", 1.5);
  const double yr = p.body("hand_r").y();
  p.set("elbow_r", 1.5, "shoulder_rot_r", 0.3);
  EXPECT_NEAR(p.a[kShoulderRotR], 0.3, 1e-12);
  EXPECT_GT(p.body("hand_r").y(), yr + 0.05);
}

TEST(BodyAngleSigns, ElbowFlexionTakesTheForearmForward) {
  Posed p;
  p.set("elbow_l", 0.0);
  const double xl = p.body("hand_l").x();
  for (const auto& [joint, hand, index] : {std::tuple{"elbow_l", "hand_l", kElbowFlexL},
                                           std::tuple{"elbow_r", "hand_r", kElbowFlexR}}) {
    p.set(joint, 0.5);
    EXPECT_NEAR(p.a[index], 0.5, 1e-12) << joint;
    EXPECT_GT(p.body(hand).x(), xl + 0.05) << joint;
  }
}

TEST(BodyAngleSigns, PelvisAndChestYawTurnLeft) {
  Posed p;
  p.set("lumbar_rot", 0.25);
  EXPECT_NEAR(p.a[kPelvisYaw], 0.0, 1e-12);
  EXPECT_NEAR(p.a[kChestYaw], 0.25, 1e-9);
  EXPECT_LT(p.body("upper_arm_l").x(), -0.03) << "turning left takes the left shoulder back";
  // The whole body turned 0.3 rad about W z (root quaternion): both yaws.
  mj_resetData(p.m.get(), p.d.get());
  p.d->qpos[3] = std::cos(0.15), p.d->qpos[6] = std::sin(0.15);
  p.view.update(p.d->qpos, p.d->qvel);
  p.probe.measure(p.view, p.a);
  EXPECT_NEAR(p.a[kPelvisYaw], 0.3, 1e-9);
  EXPECT_NEAR(p.a[kChestYaw], 0.3, 1e-9);
}

// Splits a CSV line (armswing's fields hold no commas).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');) out.push_back(field);
  return out;
}

TEST(BodyAngleColumns, AShortWalkLogsThemAndTheSummaryTheirRanges) {
  const Config config = loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/static.yaml", {"gait.steps=6"});
  const fs::path out = fs::temp_directory_path() / ("armswing_body_angles_" + std::to_string(::getpid()));
  const RunSummary s = runWalk(config, out.string(), false);
  ASSERT_EQ(s.status, "finished") << s.reason;

  std::ifstream csv(out / "timeseries.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, size_t> at;
  for (size_t i = 0; i < header.size(); ++i) at[header[i]] = i;
  for (const auto& [name, unit] : kNewColumns) ASSERT_TRUE(at.count(name)) << name;
  const std::set<std::string> phases = {"none", "heel", "flat", "toe"};
  std::set<std::string> seen;
  long rows = 0;
  for (; std::getline(csv, line); ++rows) {
    const std::vector<std::string> f = split(line);
    ASSERT_EQ(f.size(), header.size()) << "row " << rows;
    for (const auto& [name, unit] : kNewColumns) {
      const std::string& v = f[at[name]];
      if (unit == "–") {
        EXPECT_TRUE(phases.count(v)) << name << " = '" << v << "' in row " << rows;
        seen.insert(v);
      } else {
        EXPECT_TRUE(std::isfinite(std::stod(v))) << name << " in row " << rows;
      }
    }
    // The contact phases agree with the support column.
    const std::string& support = f[at["support"]];
    const std::string& cl = f[at["contact_l"]];
    const std::string& cr = f[at["contact_r"]];
    EXPECT_EQ(support == "left", cl != "none" && cr == "none") << "row " << rows;
    EXPECT_EQ(support == "right", cl == "none" && cr != "none") << "row " << rows;
    EXPECT_EQ(support == "double", cl != "none" && cr != "none") << "row " << rows;
    // The angular-momentum budget's groups add up to the whole body (each printed to 1e-6 N·m·s).
    const double groups = std::stod(f[at["hz_legs"]]) + std::stod(f[at["hz_arms"]]) + std::stod(f[at["hz_trunk"]]);
    EXPECT_NEAR(groups, std::stod(f[at["hz_total"]]), 2.5e-6) << "row " << rows;
    EXPECT_GE(std::stod(f[at["hz_segments_abs"]]) + 2e-6, std::abs(std::stod(f[at["hz_total"]]))) << "row " << rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_TRUE(seen.count("none") && seen.size() >= 2) << "both swing and contact phases are logged";

  std::ifstream js(out / "summary.json");
  const nlohmann::json ss = nlohmann::json::parse(js)["steady_state"];
  ASSERT_TRUE(ss["valid"].get<bool>());
  for (const BodyAngleName& n : bodyAngleNames()) {
    const char* side = n.side == 0 ? "left" : "right";
    const auto pick = [&](const char* key) {
      const nlohmann::json& j = ss[key][n.joint];
      return (n.side < 0 ? j : j[side]).get<double>();
    };
    const double lo = pick("joint_min_deg"), hi = pick("joint_max_deg"), range = pick("joint_range_deg");
    EXPECT_LE(lo, hi) << n.joint;
    EXPECT_NEAR(range, hi - lo, 1e-9) << n.joint;
  }
  EXPECT_GT(ss["joint_range_deg"]["knee_flex"]["left"].get<double>(), 5.0) << "the swing leg's knee bends";
  // The arms' block shows the same extents, and the measures set beside people's are there.
  for (const char* side : {"left", "right"}) {
    const nlohmann::json& arm = ss["arms"][side];
    EXPECT_EQ(arm["shoulder_flex_deg"]["range"], ss["shoulder_flex_range_deg"][side]) << side;
    EXPECT_NEAR(arm["shoulder_flex_deg"]["max"].get<double>() - arm["shoulder_flex_deg"]["min"].get<double>(),
                arm["shoulder_flex_deg"]["range"].get<double>(), 1e-9) << side;
    EXPECT_EQ(arm["elbow_flex_deg"]["min"], ss["joint_min_deg"]["elbow_flex"][side]) << side;
    EXPECT_EQ(arm["shoulder_rot_deg"]["range"], ss["joint_range_deg"]["shoulder_rot"][side]) << side;
    EXPECT_GT(arm["shoulder_flex_amplitude_deg"]["stride"].get<double>(), 0.0) << side;
    EXPECT_GT(ss["free_moment_peak_Nm"][side].get<double>(), 0.0) << side;
  }
  EXPECT_EQ(ss["arms"]["fourier_strides"], 1) << "steps 3 and 4: one whole stride";
  const double cancellation = ss["angular_momentum_z"]["cancellation"].get<double>();
  EXPECT_GE(cancellation, ss["angular_momentum_z"]["cancellation_groups"].get<double>());
  EXPECT_LE(cancellation, 1.0);
  fs::remove_all(out);
}

}  // namespace
}  // namespace armswing::experiment
