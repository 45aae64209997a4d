#include "experiment/angular_momentum.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "sim/mujoco_support.hpp"

namespace armswing::experiment {

namespace {

// Body-name prefixes of each group (the human model's bodies, model/human_model.cpp; the trunk's
// also cover models that split the torso into abdomen and chest or have a neck).
struct GroupPrefix {
  const char* prefix;
  BodyGroup group;
};
constexpr GroupPrefix kGroupPrefixes[] = {
    {"thigh", kGroupLegs},     {"shank", kGroupLegs},   {"foot", kGroupLegs},    {"toe", kGroupLegs},
    {"upper_arm", kGroupArms}, {"forearm", kGroupArms}, {"hand", kGroupArms},    {"pelvis", kGroupTrunk},
    {"torso", kGroupTrunk},    {"abdomen", kGroupTrunk}, {"chest", kGroupTrunk}, {"neck", kGroupTrunk},
    {"head", kGroupTrunk},
};

}  // namespace

int bodyGroupOf(const char* name) {
  for (const GroupPrefix& g : kGroupPrefixes) {
    if (std::strncmp(name, g.prefix, std::strlen(g.prefix)) == 0) return g.group;
  }
  return -1;
}

AngularMomentumProbe::AngularMomentumProbe(const mjModel* m) : group_(m->nbody, -1), vel_W_body_(6, m->nbody) {
  vel_W_body_.setZero();
  for (int b = 1; b < m->nbody; ++b) {
    total_mass_ += m->body_mass[b];
    if (m->body_mass[b] <= 0.0) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    group_[b] = bodyGroupOf(name ? name : "");
    if (group_[b] < 0) {
      throw sim::MujocoError(std::string("angular-momentum budget: body '") + (name ? name : "?") +
                             "' is in no group (legs, arms, trunk)");
    }
  }
}

void AngularMomentumProbe::measure(const robot::RobotView& robot, AngularMomentumZ& out) {
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  // The bodies' velocities at their centres of mass, and the whole-body COM velocity.
  Eigen::Vector3d p_v_W_com = Eigen::Vector3d::Zero();  // momentum Σ m_b v_b, kg·m/s
  for (int b = 1; b < m->nbody; ++b) {
    if (group_[b] < 0) continue;
    mj_objectVelocity(m, d, mjOBJ_BODY, b, vel_W_body_.col(b).data(), 0);
    p_v_W_com += m->body_mass[b] * vel_W_body_.col(b).tail<3>();
  }
  const Eigen::Vector3d v_W_com = p_v_W_com / total_mass_;
  const Eigen::Map<const Eigen::Vector3d> p_W_com(d->subtree_com);  // the world body's subtree: the whole body

  out = AngularMomentumZ{};
  out.v_W_com = v_W_com;
  for (int b = 1; b < m->nbody; ++b) {
    if (group_[b] < 0) continue;
    const Eigen::Map<const Eigen::Vector3d> p_W_b(d->xipos + 3 * b);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_W_b(d->ximat + 9 * b);
    const Eigen::Map<const Eigen::Vector3d> I_b(m->body_inertia + 3 * b);  // principal, in the inertial frame
    const Eigen::Vector3d w_W_b = vel_W_body_.col(b).head<3>();
    const Eigen::Vector3d v_W_b = vel_W_body_.col(b).tail<3>();
    const Eigen::Vector3d h_spin = R_W_b * I_b.cwiseProduct(R_W_b.transpose() * w_W_b);
    const Eigen::Vector3d h_orbit = m->body_mass[b] * (p_W_b - p_W_com).cross(v_W_b - v_W_com);
    const double h_z = h_orbit.z() + h_spin.z();
    out.h_z_group[group_[b]] += h_z;
    out.h_z_abs_segments += std::abs(h_z);
  }
  for (double h : out.h_z_group) out.h_z_total += h;
}

void AngularMomentumTally::add(const AngularMomentumZ& h) {
  double abs_groups = 0.0;
  for (int g = 0; g < kBodyGroupCount; ++g) {
    sum2_group_[g] += h.h_z_group[g] * h.h_z_group[g];
    abs_groups += std::abs(h.h_z_group[g]);
  }
  sum2_total_ += h.h_z_total * h.h_z_total;
  sum2_abs_groups_ += abs_groups * abs_groups;
  sum2_abs_segments_ += h.h_z_abs_segments * h.h_z_abs_segments;
  ++count_;
}

AngularMomentumBudget AngularMomentumTally::result() const {
  AngularMomentumBudget b;
  b.samples = count_;
  const double nan = std::nan("");
  const auto rms = [this, nan](double sum2) { return count_ ? std::sqrt(sum2 / count_) : nan; };
  for (int g = 0; g < kBodyGroupCount; ++g) b.rms_group[g] = rms(sum2_group_[g]);
  b.rms_total = rms(sum2_total_);
  b.rms_abs_groups = rms(sum2_abs_groups_);
  b.rms_abs_segments = rms(sum2_abs_segments_);
  b.cancellation = b.rms_abs_segments > 0.0 ? 1.0 - b.rms_total / b.rms_abs_segments : nan;
  b.cancellation_groups = b.rms_abs_groups > 0.0 ? 1.0 - b.rms_total / b.rms_abs_groups : nan;
  return b;
}

}  // namespace armswing::experiment
