#include "experiment/walk_tasks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "model/human_model.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {

namespace {

// MuJoCo id of a named object; throws if the model lacks it.
int idOf(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw sim::MujocoError(std::string("model has no ") + mju_type2Str(type) + " '" + name + "'");
  return id;
}

}  // namespace

WalkFrames walkFrames(const mjModel* m) {
  namespace names = model::names;
  WalkFrames f;
  f.sole_site = {idOf(m, mjOBJ_SITE, names::kSoleSiteL), idOf(m, mjOBJ_SITE, names::kSoleSiteR)};
  f.heel_site = {idOf(m, mjOBJ_SITE, names::kHeelSiteL), idOf(m, mjOBJ_SITE, names::kHeelSiteR)};
  f.toe_site = {idOf(m, mjOBJ_SITE, names::kToeSiteL), idOf(m, mjOBJ_SITE, names::kToeSiteR)};
  f.pelvis = idOf(m, mjOBJ_BODY, names::kPelvis);
  f.torso = idOf(m, mjOBJ_BODY, names::kTorso);
  f.head = idOf(m, mjOBJ_BODY, names::kHead);
  return f;
}

std::vector<wbc::TaskSpec> walkTasks(const WalkFrames& f, bool chest_yaw_free) {
  using wbc::TaskKind;
  std::vector<wbc::TaskSpec> t(kWalkTaskCount);
  t[kTaskComX] = {"com_x", TaskKind::Com, -1, -1, -1, {0}, {}, -1, wbc::ContactType::None, true};
  t[kTaskComY] = {"com_y", TaskKind::Com, -1, -1, -1, {1}, {}, -1};
  t[kTaskPelvisZ] = {"pelvis_z", TaskKind::Position, f.pelvis, -1, -1, {2}, {}, -1};
  t[kTaskPelvisOri] = {"pelvis_ori", TaskKind::Orientation, f.pelvis, -1, -1, {0, 1, 2}, {}, -1};
  const std::vector<int> chest_axes = chest_yaw_free ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2};
  t[kTaskChestOri] = {"chest_ori", TaskKind::Orientation, f.torso, -1, -1, chest_axes, {}, -1};
  t[kTaskHeadOri] = {"head_ori", TaskKind::Orientation, f.head, -1, -1, {0, 1, 2}, {}, -1};
  for (int foot = 0; foot < 2; ++foot) {
    const char* side = foot == 0 ? "_l" : "_r";
    t[foot == 0 ? kTaskSwingPosL : kTaskSwingPosR] = {std::string("swing_pos") + side, TaskKind::Position, -1,
                                                      f.sole_site[foot], -1, {0, 1, 2}, {}, foot};
    t[foot == 0 ? kTaskSwingOriL : kTaskSwingOriR] = {std::string("swing_ori") + side, TaskKind::Orientation, -1,
                                                      f.sole_site[foot], -1, {0, 1, 2}, {}, foot};
    // A sole on its heel or toe edge turns about the edge (W y): its pitch is the one free angle.
    t[foot == 0 ? kTaskRollL : kTaskRollR] = {std::string("roll") + side, TaskKind::Orientation, -1, f.sole_site[foot],
                                              -1, {1}, {}, foot, wbc::ContactType::Line5};
  }
  return t;
}

void fillWalkTargets(const gait::GaitSample& s, const PaperHolds& holds, const WalkFrames& frames,
                      wbc::TaskReference& ref) {
  ref.contacts = contactSetOf(s.contacts, frames);
  for (int axis = 0; axis < 2; ++axis) {
    wbc::TaskTarget& com = ref.targets[axis == 0 ? kTaskComX : kTaskComY];
    com.x[0] = s.p_W_com[axis];
    com.v[0] = s.v_W_com[axis];
    com.a[0] = s.a_W_com[axis];
  }
  // The pelvis height: held at standing, or as the legs reach (a plan with hip_from_legs).
  wbc::TaskTarget& hip = ref.targets[kTaskPelvisZ];
  hip.x[0] = holds.z_W_pelvis;
  if (holds.hip_from_legs) {
    hip.x[0] = s.z_W_hip;
    hip.v[0] = s.vz_W_hip;
    hip.a[0] = s.az_W_hip;
  }
  ref.targets[kTaskPelvisOri].R = holds.R_W_pelvis;
  ref.targets[kTaskChestOri].R = holds.R_W_torso;
  ref.targets[kTaskHeadOri].R = holds.R_W_head;
  for (int task : {kTaskSwingPosL, kTaskSwingPosR}) {
    ref.targets[task].x = s.p_W_swing;
    ref.targets[task].v = s.v_W_swing;
    ref.targets[task].a = s.a_W_swing;
  }
  // The swing sole at its planned pitch (level for flat feet), and a rolling sole's pitch: a
  // rotation about W y by −pitch (toe up +), ω_y = −pitch rate.
  for (int foot = 0; foot < 2; ++foot) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-s.pitch[foot], Eigen::Vector3d::UnitY()).toRotationMatrix();
    wbc::TaskTarget& swing = ref.targets[foot == 0 ? kTaskSwingOriL : kTaskSwingOriR];
    wbc::TaskTarget& roll = ref.targets[foot == 0 ? kTaskRollL : kTaskRollR];
    swing.R = roll.R = R;
    swing.v = Eigen::Vector3d(0.0, -s.pitch_rate[foot], 0.0);
    swing.a = Eigen::Vector3d(0.0, -s.pitch_acc[foot], 0.0);
    roll.v[0] = -s.pitch_rate[foot];
    roll.a[0] = -s.pitch_acc[foot];
  }
  // Load share in double support: where the reference ZMP lies between the feet's load points. It
  // blends from the old stance foot to the new one, so the foot about to lift carries nothing at
  // the end of double support and the one just landed carries nothing at its start.
  const Eigen::Vector2d pL = s.p_W_load[0], pR = s.p_W_load[1];
  const Eigen::Vector2d LR = pL - pR;
  ref.load_share_left = std::clamp((s.p_W_zmp - pR).dot(LR) / LR.squaredNorm(), 0.0, 1.0);
}

double comTaskError(const Eigen::VectorXd& e) {
  return std::sqrt(e[kTaskComX] * e[kTaskComX] + e[kTaskComY] * e[kTaskComY]);
}

wbc::Contact contactOf(gait::FootPhase phase, const WalkFrames& f, int foot) {
  switch (phase) {
    case gait::FootPhase::None: return {wbc::ContactType::None, -1};
    case gait::FootPhase::Heel: return {wbc::ContactType::Line5, f.heel_site[foot]};
    case gait::FootPhase::Flat: return {wbc::ContactType::Sole6, f.sole_site[foot]};
    case gait::FootPhase::Toe: return {wbc::ContactType::Line5, f.toe_site[foot]};
  }
  return {};
}

wbc::ContactSet contactSetOf(const gait::ContactSchedule& schedule, const WalkFrames& f) {
  return {contactOf(schedule.foot[0], f, 0), contactOf(schedule.foot[1], f, 1)};
}

std::vector<wbc::ContactSet> allContactSets(const WalkFrames& f) {
  using gait::FootPhase;
  const FootPhase phases[] = {FootPhase::Flat, FootPhase::None, FootPhase::Heel, FootPhase::Toe};
  std::vector<wbc::ContactSet> sets;
  for (FootPhase l : phases) {
    for (FootPhase r : phases) {
      if (l == FootPhase::None && r == FootPhase::None) continue;
      sets.push_back(contactSetOf(gait::ContactSchedule{{l, r}}, f));
    }
  }
  return sets;
}

}  // namespace armswing::experiment
