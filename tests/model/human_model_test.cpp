// Tests of the human model generator: the MJCF loads in MuJoCo and has the promised structure,
// mass, geometry and sign conventions.
#include "model/human_model.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace am = armswing::model;

namespace {

// MuJoCo error handler that throws instead of waiting for Enter.
void throwingMujocoError(const char* msg) { throw std::runtime_error(std::string("MuJoCo error: ") + msg); }

// Installs the throwing MuJoCo error handler once for the whole test binary.
const bool kHandlerInstalled = [] {
  mju_user_error = throwingMujocoError;
  return true;
}();

// Owning pointers for mjModel / mjData.
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Writes the MJCF to a temp file and loads it with mj_loadXML; fails the test on a load error.
ModelPtr loadMjcf(const std::string& xml) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("armswing_model_test_" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(path);
    out << xml;
  }
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.string().c_str(), nullptr, err, sizeof err);
  std::filesystem::remove(path);
  EXPECT_NE(m, nullptr) << err;
  EXPECT_STREQ(err, "") << "MuJoCo warning/error while loading";
  return ModelPtr(m);
}

// A built and loaded subject with data at the zero pose (kinematics computed).
struct Loaded {
  am::HumanModel hm;
  ModelPtr m;
  DataPtr d;
};

// Builds, loads and runs mj_kinematics + mj_comPos at qpos0.
Loaded load(const am::BodyParams& p = {}) {
  Loaded l{am::buildHumanModel(p), nullptr, nullptr};
  l.m = loadMjcf(l.hm.mjcf);
  if (!l.m) throw std::runtime_error("model did not load");
  l.d.reset(mj_makeData(l.m.get()));
  mj_kinematics(l.m.get(), l.d.get());
  mj_comPos(l.m.get(), l.d.get());
  return l;
}

// The three subjects of the brief: default, small female, big male.
std::vector<am::BodyParams> subjects() {
  return {am::BodyParams{}, am::BodyParams{1.55, 50.0, am::Sex::Female}, am::BodyParams{1.95, 100.0, am::Sex::Male}};
}

// Id of a named object, failing the test if absent.
int id(const mjModel* m, mjtObj type, const char* name) {
  const int i = mj_name2id(m, type, name);
  EXPECT_GE(i, 0) << "missing " << name;
  return i;
}

// World position of a body after setting one joint to `angle` (others at zero).
std::array<double, 3> bodyPosWithJoint(Loaded& l, const char* joint, double angle, const char* body) {
  mj_resetData(l.m.get(), l.d.get());
  l.d->qpos[l.m->jnt_qposadr[id(l.m.get(), mjOBJ_JOINT, joint)]] = angle;
  mj_kinematics(l.m.get(), l.d.get());
  const double* p = l.d->xpos + 3 * id(l.m.get(), mjOBJ_BODY, body);
  return {p[0], p[1], p[2]};
}

// World position of a point given in a body's frame, after setting one joint to `angle`.
std::array<double, 3> pointWithJoint(Loaded& l, const char* joint, double angle, const char* body,
                                     std::array<double, 3> local) {
  bodyPosWithJoint(l, joint, angle, body);
  const int b = id(l.m.get(), mjOBJ_BODY, body);
  const double* R = l.d->xmat + 9 * b;
  const double* p = l.d->xpos + 3 * b;
  std::array<double, 3> w{};
  for (int i = 0; i < 3; ++i) w[i] = p[i] + R[3 * i] * local[0] + R[3 * i + 1] * local[1] + R[3 * i + 2] * local[2];
  return w;
}

// Highest world z reached by any non-floor geom at the current kinematics.
double topOfGeoms(const mjModel* m, const mjData* d) {
  double top = -1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE) continue;
    const double* R = d->geom_xmat + 9 * g;  // row-major; column k = local axis k in world
    const double* s = m->geom_size + 3 * g;
    double z = d->geom_xpos[3 * g + 2];
    if (m->geom_type[g] == mjGEOM_SPHERE) z += s[0];
    else if (m->geom_type[g] == mjGEOM_CAPSULE) z += std::abs(R[8]) * s[1] + s[0];
    else if (m->geom_type[g] == mjGEOM_BOX) z += std::abs(R[6]) * s[0] + std::abs(R[7]) * s[1] + std::abs(R[8]) * s[2];
    top = std::max(top, z);
  }
  return top;
}

}  // namespace

// All three subjects load without error and have 6 + 26 dofs and 26 motors.
TEST(HumanModel, LoadsForAllSubjectsWithExpectedSizes) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    EXPECT_EQ(l.m->nv, 32);
    EXPECT_EQ(l.m->nq, 33);
    EXPECT_EQ(l.m->nu, 26);
    EXPECT_EQ(l.m->njnt, 27);
    EXPECT_EQ(l.m->nbody, 16);  // world + 15 segments
    EXPECT_EQ(l.m->jnt_type[0], mjJNT_FREE);
    EXPECT_STREQ(mj_id2name(l.m.get(), mjOBJ_JOINT, 0), am::names::kRootJoint);
    EXPECT_EQ(l.m->jnt_bodyid[0], id(l.m.get(), mjOBJ_BODY, am::names::kPelvis));
    EXPECT_DOUBLE_EQ(l.m->opt.timestep, 0.001);
    EXPECT_EQ(l.m->opt.integrator, mjINT_EULER);
    EXPECT_EQ(l.m->njmax, 500);
    EXPECT_EQ(l.m->nconmax, 100);
    EXPECT_EQ(l.m->nstack, 1000000);
  }
}

// The model's memory sizes (an explicit stack: MuJoCo's default for njmax 500 would be tens of MB,
// zeroed by every mj_makeData) hold a body that has fallen and lies on the floor, for each subject:
// no contact or constraint overflow, and the stack used stays far inside its size (running out of
// it is an mju_error, which throws here).
TEST(HumanModel, MemorySizesHoldABodyLyingOnTheFloor) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    mjModel* m = l.m.get();
    mjData* d = l.d.get();
    mj_resetData(m, d);
    for (int i = 0; i < 3000; ++i) mj_step(m, d);  // 3 s without torques: it falls and comes to rest
    EXPECT_LT(d->qpos[2], 0.4) << "the pelvis should lie near the floor";
    EXPECT_GT(d->maxuse_con, 8) << "more contacts than a standing body's";
    EXPECT_EQ(d->warning[mjWARN_CONTACTFULL].number, 0);
    EXPECT_EQ(d->warning[mjWARN_CNSTRFULL].number, 0);
    EXPECT_LT(d->maxuse_con, m->nconmax / 2);
    EXPECT_LT(d->maxuse_efc, m->njmax / 2);
    EXPECT_LT(d->maxuse_stack, m->nstack / 10);
  }
}

// Actuator i drives hinge i+1, names and order match JointSpec, limits match the spec.
TEST(HumanModel, ActuatorsAndJointsFollowJointSpecOrder) {
  auto l = load();
  const auto& js = l.hm.joints;
  ASSERT_EQ(js.size(), 26u);
  const char* expected[26] = {"hip_flex_l",    "hip_add_l",      "hip_rot_l",      "knee_l",      "ankle_flex_l",
                              "ankle_inv_l",   "hip_flex_r",     "hip_add_r",      "hip_rot_r",   "knee_r",
                              "ankle_flex_r",  "ankle_inv_r",    "lumbar_flex",    "lumbar_bend", "lumbar_rot",
                              "neck_flex",     "neck_bend",      "neck_rot",       "shoulder_flex_l",
                              "shoulder_add_l", "shoulder_rot_l", "elbow_l",        "shoulder_flex_r",
                              "shoulder_add_r", "shoulder_rot_r", "elbow_r"};
  for (int i = 0; i < 26; ++i) {
    SCOPED_TRACE(js[i].name);
    EXPECT_EQ(js[i].name, expected[i]);
    const int j = i + 1;
    EXPECT_EQ(l.m->jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(mj_id2name(l.m.get(), mjOBJ_JOINT, j), js[i].name);
    EXPECT_EQ(l.m->jnt_qposadr[j], 7 + i);
    EXPECT_EQ(l.m->jnt_dofadr[j], 6 + i);
    EXPECT_EQ(l.m->actuator_trntype[i], mjTRN_JOINT);
    EXPECT_EQ(l.m->actuator_trnid[2 * i], j);
    EXPECT_EQ(mj_id2name(l.m.get(), mjOBJ_ACTUATOR, i), js[i].name);
    EXPECT_DOUBLE_EQ(l.m->actuator_gear[6 * i], 1.0);
    EXPECT_TRUE(l.m->actuator_ctrllimited[i]);
    EXPECT_DOUBLE_EQ(l.m->actuator_ctrlrange[2 * i], -js[i].torque_limit_Nm);
    EXPECT_DOUBLE_EQ(l.m->actuator_ctrlrange[2 * i + 1], js[i].torque_limit_Nm);
    EXPECT_TRUE(l.m->jnt_limited[j]);
    EXPECT_DOUBLE_EQ(l.m->jnt_range[2 * j], js[i].range_lo_rad);
    EXPECT_DOUBLE_EQ(l.m->jnt_range[2 * j + 1], js[i].range_hi_rad);
    EXPECT_LT(js[i].range_lo_rad, js[i].range_hi_rad);
    EXPECT_GE(js[i].nominal_rad, js[i].range_lo_rad);
    EXPECT_LE(js[i].nominal_rad, js[i].range_hi_rad);
    EXPECT_GT(js[i].torque_limit_Nm, 0.0);
  }
}

// Passive forces are zero: no damping, armature, springs or friction loss anywhere.
TEST(HumanModel, NoPassiveDynamics) {
  auto l = load();
  for (int i = 0; i < l.m->nv; ++i) {
    EXPECT_EQ(l.m->dof_damping[i], 0.0);
    EXPECT_EQ(l.m->dof_armature[i], 0.0);
    EXPECT_EQ(l.m->dof_frictionloss[i], 0.0);
  }
  for (int j = 0; j < l.m->njnt; ++j) EXPECT_EQ(l.m->jnt_stiffness[j], 0.0);
  for (int i = 0; i < l.m->nv; ++i) l.d->qvel[i] = 0.3 * (i % 5 - 2);
  mj_forward(l.m.get(), l.d.get());
  for (int i = 0; i < l.m->nv; ++i) EXPECT_EQ(l.d->qfrc_passive[i], 0.0);
}

// The segment masses add up to the body mass, in the MJCF and in HumanModel.
TEST(HumanModel, TotalMassEqualsBodyMass) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    double sum = 0;
    for (int b = 0; b < l.m->nbody; ++b) sum += l.m->body_mass[b];
    EXPECT_NEAR(sum, p.mass_kg, 1e-9);
    EXPECT_NEAR(l.hm.total_mass_kg, p.mass_kg, 1e-9);
    for (int b = 1; b < l.m->nbody; ++b) EXPECT_GT(l.m->body_mass[b], 0.0) << mj_id2name(l.m.get(), mjOBJ_BODY, b);
  }
}

// Whole-body COM at the zero pose sits at 55-60 % of stature, centred over the feet.
TEST(HumanModel, WholeBodyComHeightIsAnthropometric) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    const double* com = l.d->subtree_com;  // world body subtree = whole model
    EXPECT_GT(com[2] / p.height_m, 0.55);
    EXPECT_LT(com[2] / p.height_m, 0.60);
    EXPECT_NEAR(com[1], 0.0, 1e-12);
    // COM above the support area: between heel and toe of the feet.
    const double* sole = l.d->site_xpos + 3 * id(l.m.get(), mjOBJ_SITE, am::names::kSoleSiteL);
    EXPECT_LT(std::abs(com[0] - sole[0]), l.hm.foot_length_m / 2);
  }
}

// Both soles are at z = 0, level and aligned with the world at the zero pose.
TEST(HumanModel, SolesOnTheFloorAtZeroPose) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    for (const char* site : {am::names::kSoleSiteL, am::names::kSoleSiteR}) {
      const int s = id(l.m.get(), mjOBJ_SITE, site);
      EXPECT_NEAR(l.d->site_xpos[3 * s + 2], 0.0, 1e-9) << site;
      const double* R = l.d->site_xmat + 9 * s;
      for (int k = 0; k < 9; ++k) EXPECT_NEAR(R[k], (k % 4 == 0) ? 1.0 : 0.0, 1e-12);
    }
    // The foot boxes' bottom faces touch z = 0, and no geom is below the floor.
    for (const char* geom : {am::names::kFootGeomL, am::names::kFootGeomR}) {
      const int g = id(l.m.get(), mjOBJ_GEOM, geom);
      EXPECT_EQ(l.m->geom_type[g], mjGEOM_BOX);
      EXPECT_NEAR(l.d->geom_xpos[3 * g + 2] - l.m->geom_size[3 * g + 2], 0.0, 1e-9);
      EXPECT_NEAR(2 * l.m->geom_size[3 * g], l.hm.foot_length_m, 1e-12);
      EXPECT_NEAR(2 * l.m->geom_size[3 * g + 1], l.hm.foot_width_m, 1e-12);
      EXPECT_NEAR(2 * l.m->geom_size[3 * g + 2], l.hm.ankle_height_m, 1e-12);
    }
    // Sole sites are the centres of the foot boxes' bottom faces.
    const int gl = id(l.m.get(), mjOBJ_GEOM, am::names::kFootGeomL);
    const int sl = id(l.m.get(), mjOBJ_SITE, am::names::kSoleSiteL);
    EXPECT_NEAR(l.d->site_xpos[3 * sl], l.d->geom_xpos[3 * gl], 1e-12);
    EXPECT_NEAR(l.d->site_xpos[3 * sl + 1], l.d->geom_xpos[3 * gl + 1], 1e-12);
  }
}

// Standing height (top of the head) comes out within 5 % of the requested stature.
TEST(HumanModel, StandingHeightMatchesStature) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    EXPECT_NEAR(topOfGeoms(l.m.get(), l.d.get()) / p.height_m, 1.0, 0.05);
  }
}

// HumanModel's reported numbers agree with the kinematics of the MJCF.
TEST(HumanModel, ReportedDimensionsMatchKinematics) {
  for (const auto& p : subjects()) {
    auto l = load(p);
    const auto pos = [&](const char* b) { return l.d->xpos + 3 * id(l.m.get(), mjOBJ_BODY, b); };
    EXPECT_NEAR(pos("thigh_l")[2] - pos("foot_l")[2], l.hm.leg_length_m, 1e-12);
    EXPECT_NEAR(pos("foot_l")[2], l.hm.ankle_height_m, 1e-12);
    EXPECT_NEAR(pos("thigh_l")[1] - pos("thigh_r")[1], l.hm.hip_width_m, 1e-12);
    EXPECT_NEAR(pos("pelvis")[2], l.hm.ankle_height_m + l.hm.leg_length_m, 1e-12);
    EXPECT_NEAR(pos("pelvis")[1], 0.0, 1e-12);
    // Ankle sits 25 % of the foot length in front of the heel.
    const int g = id(l.m.get(), mjOBJ_GEOM, am::names::kFootGeomL);
    const double heel_x = l.d->geom_xpos[3 * g] - l.m->geom_size[3 * g];
    EXPECT_NEAR(pos("foot_l")[0] - heel_x, 0.25 * l.hm.foot_length_m, 1e-12);
    // Plausible anthropometry: legs about 53 % of stature, foot about 15 %.
    EXPECT_NEAR(l.hm.leg_length_m / p.height_m, 0.5, 0.05);
    EXPECT_NEAR(l.hm.foot_length_m / p.height_m, 0.145, 0.02);
  }
}

// Lengths scale with stature and torque limits with mass*height.
TEST(HumanModel, ScalesWithSubject) {
  const auto a = am::buildHumanModel({1.75, 73.0, am::Sex::Male});
  const auto b = am::buildHumanModel({1.95, 100.0, am::Sex::Male});
  EXPECT_NEAR(b.leg_length_m / a.leg_length_m, 1.95 / 1.75, 1e-12);
  EXPECT_NEAR(b.foot_length_m / a.foot_length_m, 1.95 / 1.75, 1e-12);
  for (std::size_t i = 0; i < a.joints.size(); ++i)
    EXPECT_NEAR(b.joints[i].torque_limit_Nm / a.joints[i].torque_limit_Nm, (100.0 / 73.0) * (1.95 / 1.75), 1e-12);
  EXPECT_NEAR(a.joints[3].torque_limit_Nm, 250.0, 1e-9);  // knee_l at the torque reference subject
}

// Body parts never collide with each other; everything but the floor can hit the floor.
TEST(HumanModel, OnlyBodyFloorContacts) {
  auto l = load();
  const int floor = id(l.m.get(), mjOBJ_GEOM, am::names::kFloorGeom);
  const int patch = id(l.m.get(), mjOBJ_GEOM, am::names::kFloorPatchGeom);
  const int before = id(l.m.get(), mjOBJ_GEOM, am::names::kFloorBeforeGeom);
  const int after = id(l.m.get(), mjOBJ_GEOM, am::names::kFloorAfterGeom);
  const auto ground = [&](int g) { return g == floor || g == patch || g == before || g == after; };
  for (int g = 0; g < l.m->ngeom; ++g) {
    if (ground(g)) continue;
    EXPECT_TRUE(l.m->geom_contype[g] & l.m->geom_conaffinity[floor]) << mj_id2name(l.m.get(), mjOBJ_GEOM, g);
    EXPECT_TRUE(l.m->geom_contype[g] & l.m->geom_conaffinity[patch]) << mj_id2name(l.m.get(), mjOBJ_GEOM, g);
    for (int h = 0; h < l.m->ngeom; ++h)
      if (!ground(h)) {
        EXPECT_FALSE(l.m->geom_contype[g] & l.m->geom_conaffinity[h]) << g << "," << h;
      }
  }
  // The floor boxes are parked well below the floor until a world places them.
  for (int g : {patch, before, after}) EXPECT_LT(l.m->geom_pos[3 * g + 2], -1.0);
  // Lower the body 1 mm into the floor with a crouch: only foot boxes touch (8 box corners).
  l.d->qpos[2] -= 0.001;
  mj_forward(l.m.get(), l.d.get());
  ASSERT_GT(l.d->ncon, 0);
  for (int c = 0; c < l.d->ncon; ++c) {
    const auto& con = l.d->contact[c];
    const int other = con.geom1 == floor ? con.geom2 : con.geom1;
    EXPECT_TRUE(con.geom1 == floor || con.geom2 == floor);
    const std::string name = mj_id2name(l.m.get(), mjOBJ_GEOM, other);
    EXPECT_TRUE(name == am::names::kFootGeomL || name == am::names::kFootGeomR) << name;
    EXPECT_EQ(con.dim, 3);
  }
  // A hand dropped onto the floor is detected (fall detection relies on this).
  mj_resetData(l.m.get(), l.d.get());
  l.d->qpos[2] = 0.05;  // pelvis almost on the floor: many parts below z = 0
  mj_forward(l.m.get(), l.d.get());
  bool hand_contact = false;
  for (int c = 0; c < l.d->ncon; ++c) {
    const auto& con = l.d->contact[c];
    const int other = con.geom1 == floor ? con.geom2 : con.geom1;
    hand_contact |= std::string(mj_id2name(l.m.get(), mjOBJ_GEOM, other)) == "hand_l_geom";
  }
  EXPECT_TRUE(hand_contact);
}

// Leg sign conventions: flexion forward, knee back, dorsiflexion raises toes, adduction medial.
TEST(HumanModel, LegSignConventions) {
  auto l = load();
  const double a = 0.3;
  const auto foot0 = bodyPosWithJoint(l, "hip_flex_l", 0, "foot_l");
  EXPECT_GT(bodyPosWithJoint(l, "hip_flex_l", a, "foot_l")[0], foot0[0] + 0.1);
  EXPECT_GT(bodyPosWithJoint(l, "hip_flex_r", a, "foot_r")[0], foot0[0] + 0.1);
  EXPECT_LT(bodyPosWithJoint(l, "knee_l", a, "foot_l")[0], foot0[0] - 0.05);
  EXPECT_LT(bodyPosWithJoint(l, "knee_r", a, "foot_r")[0], foot0[0] - 0.05);
  // Toe tip rises with dorsiflexion.
  const std::array<double, 3> toe{0.75 * l.hm.foot_length_m, 0, -l.hm.ankle_height_m};
  EXPECT_GT(pointWithJoint(l, "ankle_flex_l", a, "foot_l", toe)[2], 0.05);
  EXPECT_GT(pointWithJoint(l, "ankle_flex_r", a, "foot_r", toe)[2], 0.05);
  // Adduction moves the foot toward the midline (left foot at +y goes -y; right foot +y).
  const double yl = bodyPosWithJoint(l, "hip_add_l", 0, "foot_l")[1];
  const double yr = bodyPosWithJoint(l, "hip_add_r", 0, "foot_r")[1];
  EXPECT_LT(bodyPosWithJoint(l, "hip_add_l", a, "foot_l")[1], yl - 0.1);
  EXPECT_GT(bodyPosWithJoint(l, "hip_add_r", a, "foot_r")[1], yr + 0.1);
  // Internal rotation turns the toes toward the midline.
  EXPECT_LT(pointWithJoint(l, "hip_rot_l", a, "foot_l", toe)[1], yl - 0.02);
  EXPECT_GT(pointWithJoint(l, "hip_rot_r", a, "foot_r", toe)[1], yr + 0.02);
  // Inversion turns the sole toward the midline, lifting its medial edge: the left foot's -y
  // edge rises, the right foot's +y edge rises.
  const double w = l.hm.foot_width_m / 2, h = l.hm.ankle_height_m;
  EXPECT_GT(pointWithJoint(l, "ankle_inv_l", a, "foot_l", {0, -w, -h})[2],
            pointWithJoint(l, "ankle_inv_l", a, "foot_l", {0, w, -h})[2] + 0.01);
  EXPECT_GT(pointWithJoint(l, "ankle_inv_r", a, "foot_r", {0, w, -h})[2],
            pointWithJoint(l, "ankle_inv_r", a, "foot_r", {0, -w, -h})[2] + 0.01);
}

// Arm and trunk sign conventions.
TEST(HumanModel, ArmAndTrunkSignConventions) {
  auto l = load();
  const double a = 0.3;
  const auto hand0 = bodyPosWithJoint(l, "shoulder_flex_r", 0, "hand_r");
  EXPECT_GT(bodyPosWithJoint(l, "shoulder_flex_r", a, "hand_r")[0], hand0[0] + 0.1);
  EXPECT_GT(bodyPosWithJoint(l, "shoulder_flex_l", a, "hand_l")[0], hand0[0] + 0.1);
  EXPECT_GT(bodyPosWithJoint(l, "elbow_l", a, "hand_l")[0], hand0[0] + 0.05);
  EXPECT_GT(bodyPosWithJoint(l, "elbow_r", a, "hand_r")[2], hand0[2]);
  // Shoulder adduction moves the hand toward (and across) the midline.
  const double yl = bodyPosWithJoint(l, "shoulder_add_l", 0, "hand_l")[1];
  EXPECT_LT(bodyPosWithJoint(l, "shoulder_add_l", a, "hand_l")[1], yl - 0.1);
  EXPECT_GT(bodyPosWithJoint(l, "shoulder_add_r", a, "hand_r")[1], -yl + 0.1);
  // Internal shoulder rotation with a flexed elbow brings the forearm toward the belly.
  {
    mj_resetData(l.m.get(), l.d.get());
    l.d->qpos[l.m->jnt_qposadr[id(l.m.get(), mjOBJ_JOINT, "elbow_l")]] = 1.5;
    mj_kinematics(l.m.get(), l.d.get());
    const double y0 = l.d->xpos[3 * id(l.m.get(), mjOBJ_BODY, "hand_l") + 1];
    l.d->qpos[l.m->jnt_qposadr[id(l.m.get(), mjOBJ_JOINT, "shoulder_rot_l")]] = a;
    mj_kinematics(l.m.get(), l.d.get());
    EXPECT_LT(l.d->xpos[3 * id(l.m.get(), mjOBJ_BODY, "hand_l") + 1], y0 - 0.05);
  }
  // Trunk: flexion forward, bend to the left, rotation turns the left shoulder back.
  const auto head0 = bodyPosWithJoint(l, "lumbar_flex", 0, "head");
  EXPECT_GT(bodyPosWithJoint(l, "lumbar_flex", a, "head")[0], head0[0] + 0.1);
  EXPECT_GT(bodyPosWithJoint(l, "lumbar_bend", a, "head")[1], head0[1] + 0.1);
  EXPECT_LT(bodyPosWithJoint(l, "lumbar_rot", a, "upper_arm_l")[0], -0.03);
  EXPECT_GT(bodyPosWithJoint(l, "lumbar_rot", a, "upper_arm_r")[0], 0.03);
  // Neck: the head's COM moves forward with flexion, left with bending.
  const auto headCom = [&](const char* j, double q) {
    return pointWithJoint(l, j, q, "head",
                          {0, 0, l.m->body_ipos[3 * id(l.m.get(), mjOBJ_BODY, "head") + 2]});
  };
  EXPECT_GT(headCom("neck_flex", a)[0], headCom("neck_flex", 0)[0] + 0.02);
  EXPECT_GT(headCom("neck_bend", a)[1], headCom("neck_bend", 0)[1] + 0.02);
  // Neck rotation to the left turns the face (+x of the head) toward +y.
  EXPECT_GT(pointWithJoint(l, "neck_rot", a, "head", {0.1, 0, 0})[1], 0.02);
}

// Segment inertias: long axes carry the smallest moment; the principal frames stay body-aligned.
TEST(HumanModel, InertiaAxesFollowSegments) {
  auto l = load();
  for (const char* b : {"thigh_l", "shank_r", "upper_arm_l", "forearm_r"}) {
    const int i = id(l.m.get(), mjOBJ_BODY, b);
    const double* I = l.m->body_inertia + 3 * i;
    EXPECT_LT(I[2], I[0]) << b;
    EXPECT_LT(I[2], I[1]) << b;
    EXPECT_NEAR(std::abs(l.m->body_iquat[4 * i]), 1.0, 1e-12) << b;
  }
  const int f = id(l.m.get(), mjOBJ_BODY, am::names::kFootL);
  EXPECT_LT(l.m->body_inertia[3 * f], l.m->body_inertia[3 * f + 1]);
  EXPECT_LT(l.m->body_inertia[3 * f], l.m->body_inertia[3 * f + 2]);
  // Foot COM lies between heel and toe, in front of the ankle.
  EXPECT_GT(l.m->body_ipos[3 * f], 0.0);
  EXPECT_LT(l.m->body_ipos[3 * f], 0.75 * l.hm.foot_length_m);
}

// A short passive drop: the model simulates stably and lands on its feet before toppling.
TEST(HumanModel, SimulatesStably) {
  auto l = load();
  mj_resetData(l.m.get(), l.d.get());
  l.d->qpos[2] += 0.01;
  for (int k = 0; k < 200; ++k) mj_step(l.m.get(), l.d.get());
  for (int i = 0; i < l.m->nq; ++i) ASSERT_TRUE(std::isfinite(l.d->qpos[i]));
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(l.d->warning[w].number, 0) << "warning " << w;
  // After 0.2 s the feet carry the weight: pelvis still near standing height.
  EXPECT_GT(l.d->qpos[2], 0.8 * (l.hm.ankle_height_m + l.hm.leg_length_m));
}

// Out-of-range subjects throw std::invalid_argument naming the parameter and value.
TEST(HumanModel, RejectsBadParameters) {
  const auto expectThrowMentioning = [](am::BodyParams p, const std::string& what) {
    try {
      am::buildHumanModel(p);
      FAIL() << "no throw for " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectThrowMentioning({0.5, 73, am::Sex::Male}, "height_m = 0.5");
  expectThrowMentioning({2.6, 73, am::Sex::Male}, "height_m = 2.6");
  expectThrowMentioning({NAN, 73, am::Sex::Male}, "height_m");
  expectThrowMentioning({1.75, 10, am::Sex::Female}, "mass_kg = 10");
  expectThrowMentioning({1.75, 250, am::Sex::Female}, "mass_kg = 250");
  EXPECT_NO_THROW(am::buildHumanModel({1.0, 20, am::Sex::Female}));
  EXPECT_NO_THROW(am::buildHumanModel({2.5, 200, am::Sex::Male}));
}

// A missing table throws std::runtime_error naming the file.
TEST(HumanModel, MissingTableNamesFile) {
  try {
    am::buildHumanModel({}, "/nonexistent/de_leva.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/de_leva.csv"), std::string::npos);
  }
}

// Extreme allowed subjects still load and stand on the floor.
TEST(HumanModel, ExtremeSubjectsLoad) {
  for (const auto& p : {am::BodyParams{1.0, 20, am::Sex::Female}, am::BodyParams{2.5, 200, am::Sex::Male}}) {
    auto l = load(p);
    const int s = id(l.m.get(), mjOBJ_SITE, am::names::kSoleSiteR);
    EXPECT_NEAR(l.d->site_xpos[3 * s + 2], 0.0, 1e-9);
  }
}

// Sex names round-trip.
TEST(HumanModel, SexNames) {
  EXPECT_EQ(am::toString(am::Sex::Female), "female");
  EXPECT_EQ(am::sexFromString(am::toString(am::Sex::Male)), am::Sex::Male);
  EXPECT_EQ(am::sexFromString("female"), am::Sex::Female);
  EXPECT_THROW(am::sexFromString("robot"), std::invalid_argument);
}
