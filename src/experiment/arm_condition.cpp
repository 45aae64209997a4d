#include "experiment/arm_condition.hpp"

#include <cmath>
#include <string>

#include "robot/robot_view.hpp"
#include "sim/mujoco_support.hpp"

namespace armswing::experiment {

namespace {

// Carrying pose: shoulders flexed 17°, elbows bent 83°, so the hands are in front of the hips.
constexpr double kCarryShoulderFlexRad = 0.3, kCarryElbowRad = 1.45;

// Actuated index of a named hinge (actuator i drives joint i + 1); throws if the model lacks it.
int actuatedIndex(const mjModel* m, const std::string& name) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (j < 1) throw sim::MujocoError("model has no joint '" + name + "'");
  return j - 1;
}

// Quintic smoothstep of u ∈ [0, 1] and its first two derivatives with respect to u.
struct Step {
  double s, ds, dds;
};
Step smoothstep(double u) {
  if (u <= 0.0) return {0.0, 0.0, 0.0};
  if (u >= 1.0) return {1.0, 0.0, 0.0};
  return {u * u * u * (10 - 15 * u + 6 * u * u), 30 * u * u * (1 - u) * (1 - u), 60 * u * (1 - u) * (1 - 2 * u)};
}

}  // namespace

ArmCondition::ArmCondition(ArmTask task, double amplitude_deg, const mjModel* m)
    : task_(task), amplitude_rad_(amplitude_deg * M_PI / 180.0) {
  for (int side = 0; side < 2; ++side) {
    const std::string sd = side == 0 ? "_l" : "_r";
    shoulder_flex_[side] = actuatedIndex(m, "shoulder_flex" + sd);
    for (const char* joint : {"shoulder_flex", "shoulder_add", "shoulder_rot", "elbow"}) {
      arm_joints_.push_back(actuatedIndex(m, joint + sd));
    }
    hand_[side] = mj_name2id(m, mjOBJ_BODY, ("hand" + sd).c_str());
    if (hand_[side] < 0) throw sim::MujocoError("model has no body 'hand" + sd + "'");
  }
}

void ArmCondition::poseArms(const mjModel* m, mjtNum* qpos) const {
  if (task_ != ArmTask::Carry) return;
  for (int side = 0; side < 2; ++side) {
    qpos[robot::kBaseQposDim + shoulder_flex_[side]] = kCarryShoulderFlexRad;
    qpos[robot::kBaseQposDim + arm_joints_[4 * side + 3]] = kCarryElbowRad;
  }
}

void ArmCondition::addTasks(const mjModel* m, const mjData* d, const WalkFrames& frames,
                            std::vector<wbc::TaskSpec>& tasks) {
  first_task_ = task_ == ArmTask::None ? -1 : static_cast<int>(tasks.size());
  switch (task_) {
    case ArmTask::None: return;
    case ArmTask::Bound:
      tasks.push_back({"arms_bound", wbc::TaskKind::Joint, -1, -1, -1, {}, arm_joints_, -1});
      q_hold_.resize(static_cast<int>(arm_joints_.size()));
      for (int i = 0; i < q_hold_.size(); ++i) q_hold_[i] = d->qpos[robot::kBaseQposDim + arm_joints_[i]];
      return;
    case ArmTask::AntiNormal:
      tasks.push_back({"arms_anti_normal", wbc::TaskKind::Joint, -1, -1, -1, {}, {shoulder_flex_[0], shoulder_flex_[1]}, -1});
      q_hold_.resize(2);
      for (int side = 0; side < 2; ++side) q_hold_[side] = d->qpos[robot::kBaseQposDim + shoulder_flex_[side]];
      return;
    case ArmTask::Carry:
      for (int side = 0; side < 2; ++side) {
        tasks.push_back({side == 0 ? "carry_hand_l" : "carry_hand_r", wbc::TaskKind::Position, hand_[side], -1,
                         frames.torso, {0, 1, 2}, {}, -1});
        // The hand's point in the chest frame at the standing pose.
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * frames.torso);
        const Eigen::Map<const Eigen::Vector3d> p_torso(d->xpos + 3 * frames.torso), p_hand(d->xpos + 3 * hand_[side]);
        p_torso_hand_[side] = R.transpose() * (p_hand - p_torso);
      }
      return;
  }
}

void ArmCondition::fillTargets(double t, const gait::GaitPlan& plan, wbc::TaskReference& ref) const {
  if (first_task_ < 0) return;
  if (task_ == ArmTask::Bound) {
    ref.targets[first_task_].x = q_hold_;
  } else if (task_ == ArmTask::Carry) {
    for (int side = 0; side < 2; ++side) ref.targets[first_task_ + side].x = p_torso_hand_[side];
  } else {
    // Anti-normal: q = q₀ ± A e(t) cos(π (t − t_L)/T), + for the left arm, with t_L a left-foot
    // touchdown (left hip most flexed) and T the half period; the envelope e ramps in over the
    // first step and out over the last one.
    const gait::GaitParams& p = plan.params();
    const double T = p.half_period;
    double t_left = p.stand_time, t_stop = p.stand_time;
    bool found_left = false;
    for (const gait::Footstep& fs : plan.footsteps()) {
      if (fs.left && !found_left) t_left = fs.t_touchdown, found_left = true;
      t_stop = fs.t_touchdown;
    }
    const Step in = smoothstep((t - p.stand_time) / T), out = smoothstep((t_stop - t) / T);
    const double e = in.s * out.s, de = (in.ds * out.s - in.s * out.ds) / T,
                 dde = (in.dds * out.s - 2 * in.ds * out.ds + in.s * out.dds) / (T * T);
    const double w = M_PI / T, phase = w * (t - t_left);
    const double c = std::cos(phase), dc = -w * std::sin(phase), ddc = -w * w * c;
    wbc::TaskTarget& target = ref.targets[first_task_];
    for (int side = 0; side < 2; ++side) {
      const double a = (side == 0 ? 1.0 : -1.0) * amplitude_rad_;
      target.x[side] = q_hold_[side] + a * e * c;
      target.v[side] = a * (de * c + e * dc);
      target.a[side] = a * (dde * c + 2 * de * dc + e * ddc);
    }
  }
}

}  // namespace armswing::experiment
