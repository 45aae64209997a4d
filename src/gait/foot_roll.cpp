// Rolling feet: heel strike with the sole toe-up, foot flat, heel rise and toe-off, and the
// reference ZMP that runs from heel to toe under each stance sole (GaitParams::foot_roll).
//
// Step k's double support: the foot that landed at the end of step k−1 is on its heel for the
// first heel_contact of it, rolling down to flat; the foot about to swing is on its toe. Its single
// support: the stance sole is flat until heel_rise of it, then on its toe (except in the closing
// step, where the feet come to rest side by side). The toe ramp runs from heel rise to liftoff.
// The first step lifts a flat foot and the closing step lands one. Feet face W +x.
#include <algorithm>
#include <cmath>

#include "gait/gait_plan.hpp"
#include "gait/profiles.hpp"

namespace armswing::gait {

namespace {

// Fraction of the way from the rear toe to the front sole the reference ZMP jumps at heel strike,
// so the landing heel is loaded from its first tick (a ZMP still at the rear toe asked it to pull).
constexpr double kHeelStrikeLoad = 0.3;

// Fraction of the swing by which the swing sole has reached its heel-strike pitch, and by which its
// centre has come down to its heel-strike height (the swing bump still lifts it). A sole that comes
// down and levels early keeps the swing knee from folding behind the hip (79-83° at 0.8-1.4 m/s
// with 0.85 and the height following the advance; 70-76° now, people about 66°); from 1.5 m/s
// that fold, and its extension against the stance toe at heel rise, tipped the toe into a yaw slip.
// The closing step's swing, which lands flat beside the stance foot, keeps 0.85 and the height on
// the advance.
constexpr double kSwingPitchDone = 0.7;
constexpr double kSwingDropDone = 0.7;
constexpr double kClosingSwingPitchDone = 0.85;

// The last stance before the closing step toes off by this share of gait.toe_off: the closing step
// is a short one beside the stance foot, and the body is braking to its stop. With the full 50° the
// trailing toe lifted before its planned liftoff while the controller still held it as a contact,
// and the walk fell at its last landing (1.4 and 1.5 m/s).
constexpr double kClosingToeOffShare = 0.5;

// Pitch θ0 + (θ1 − θ0)·s(u) + ω0·T·launch(u), u = elapsed/T, and its rates into slot `foot` of
// `out`: s is the min-jerk blend, or the push-off ramp (`push_off`) that ends still turning at
// 2 (θ1 − θ0)/T; ω0 (rad/s) is a start rate (min-jerk only).
void pitchRamp(double theta0_rad, double theta1_rad, double elapsed_s, double duration_s, int foot,
               GaitSample& out, bool push_off = false, double rate0_rad_s = 0.0) noexcept {
  const double u = elapsed_s / duration_s;
  const Profile s = push_off ? pushOff(u) : minJerk(u);
  const Profile g = launch(u);
  const double span = theta1_rad - theta0_rad;
  const double start = rate0_rad_s * duration_s;
  out.pitch[foot] = theta0_rad + span * s.value + start * g.value;
  out.pitch_rate[foot] = (span * s.d_dtau + start * g.d_dtau) / duration_s;
  out.pitch_acc[foot] = (span * s.d2_dtau2 + start * g.d2_dtau2) / (duration_s * duration_s);
}

// Sole centre of a sole pitched by theta (toe up +) that pivots on its edge at p_W_edge, W, m.
// `toward_centre`: +1 from the heel edge, −1 from the toe edge.
Eigen::Vector3d soleCentreFromEdge(const Eigen::Vector3d& p_W_edge, double theta_rad, double half_length_m,
                                   double toward_centre) noexcept {
  return p_W_edge + toward_centre * half_length_m * Eigen::Vector3d(std::cos(theta_rad), 0.0, std::sin(theta_rad));
}

}  // namespace

double GaitPlan::liftoffPitch(int k) const noexcept {
  if (k == 1) return 0.0;
  return -params_.toe_off_pitch * (k == params_.steps ? kClosingToeOffShare : 1.0);
}

double GaitPlan::touchdownPitch(int k) const noexcept { return k == params_.steps ? 0.0 : params_.heel_strike_pitch; }

void GaitPlan::rollingFeetAt(const Phase& phase, GaitSample& out) const noexcept {
  const GaitParams& p = params_;
  const double half_L = 0.5 * p.foot_length;
  const Eigen::Vector3d x_half(half_L, 0.0, 0.0);
  out.step_index = phase.index;
  out.contacts.foot = {FootPhase::Flat, FootPhase::Flat};
  out.pitch = out.pitch_rate = out.pitch_acc = {0.0, 0.0};
  out.v_W_swing.setZero();
  out.a_W_swing.setZero();
  std::array<Eigen::Vector3d, 2> p_W_sole{p.p_W_soleL0, p.p_W_soleR0};
  out.p_W_swing = p_W_liftoff_.front();
  const int k = phase.index;
  if (k > 0) {
    const bool resting = k > p.steps;
    const auto i = static_cast<std::size_t>(resting ? p.steps - 1 : k - 1);
    const Footstep& step = footsteps_[i];
    const int swing = step.left ? 0 : 1, stance = 1 - swing;
    p_W_sole[stance] = p_W_stance_[i];
    p_W_sole[swing] = resting ? step.p_W_sole : p_W_liftoff_[i];
    out.p_W_swing = p_W_sole[swing];
    // The toe ramp: from heel rise in single support to the end of the next double support.
    const double toe_ramp_s = (1.0 - p.heel_rise) * ss_time_ + ds_time_;
    if (!resting && phase.blending && k >= 2) {
      if (phase.tau < p.heel_contact) {
        out.contacts.foot[stance] = FootPhase::Heel;
        pitchRamp(p.heel_strike_pitch, 0.0, phase.tau * ds_time_, p.heel_contact * ds_time_, stance, out);
      }
      out.contacts.foot[swing] = FootPhase::Toe;
      pitchRamp(0.0, liftoffPitch(k), (1.0 - p.heel_rise) * ss_time_ + phase.tau * ds_time_, toe_ramp_s, swing, out,
                true);
    }
    if (phase.single) {
      out.contacts.foot[swing] = FootPhase::None;
      if (k < p.steps && phase.tau >= p.heel_rise) {
        out.contacts.foot[stance] = FootPhase::Toe;
        pitchRamp(0.0, liftoffPitch(k + 1), (phase.tau - p.heel_rise) * ss_time_, toe_ramp_s, stance, out, true);
      }
      // Swing: the sole centre from its toe-off pose to its heel-strike pose, lifted by the bump;
      // the pitch from liftoff to touchdown over the first kSwingPitchDone of the swing, the height
      // change over the first kSwingDropDone (the closing step: 0.85 and with the advance).
      // A sole that pushed off on its toe leaves still turning about it (the push-off ramp's end
      // rate), its centre moving with the turn; the first step's flat sole leaves from rest.
      const double theta_lo = liftoffPitch(k), theta_td = touchdownPitch(k);
      const double rate_lo = 2.0 * theta_lo / toe_ramp_s;
      const Eigen::Vector3d v_W_lo = half_L * rate_lo * Eigen::Vector3d(std::sin(theta_lo), 0.0, -std::cos(theta_lo));
      const Eigen::Vector3d p_start = soleCentreFromEdge(p_W_liftoff_[i] + x_half, theta_lo, half_L, -1.0);
      const Eigen::Vector3d p_end = soleCentreFromEdge(step.p_W_sole - x_half, theta_td, half_L, 1.0);
      const bool closing = k == p.steps;
      swingSole(p_start, p_end, v_W_lo, phase.tau, out, closing ? 1.0 : kSwingDropDone);
      pitchRamp(theta_lo, theta_td, phase.tau * ss_time_, (closing ? kClosingSwingPitchDone : kSwingPitchDone) * ss_time_,
                swing, out, false, rate_lo);
      p_W_sole[swing] = out.p_W_swing;
    }
  }
  // Load points and the sole centres of feet on an edge (which pivot on the edge's planned place).
  for (int foot = 0; foot < 2; ++foot) {
    const FootPhase phase_f = out.contacts.foot[foot];
    out.p_W_load[foot] = p_W_sole[foot].head<2>();
    if (phase_f == FootPhase::Heel || phase_f == FootPhase::Toe) {
      const double side = phase_f == FootPhase::Heel ? -1.0 : 1.0;
      const Eigen::Vector3d p_W_edge = p_W_sole[foot] + side * x_half;
      out.p_W_load[foot] = p_W_edge.head<2>();
      p_W_sole[foot] = soleCentreFromEdge(p_W_edge, out.pitch[foot], half_L, -side);
    }
  }
  out.p_W_soleL = p_W_sole[0];
  out.p_W_soleR = p_W_sole[1];
}

Eigen::Vector2d GaitPlan::rollingZmpReference(const Phase& phase) const noexcept {
  const GaitParams& p = params_;
  const double half_L = 0.5 * p.foot_length;
  const auto support = [&](int k) { return p_W_support_[static_cast<std::size_t>(k)]; };
  // Where the ZMP enters sole k from its heel, and its toe edge.
  const auto heelIn = [&](int k) { return Eigen::Vector2d(support(k) + Eigen::Vector2d(-half_L + p.heel_zmp_margin * p.foot_length, 0.0)); };
  const auto toe = [&](int k) { return Eigen::Vector2d(support(k) + Eigen::Vector2d(half_L, 0.0)); };
  const auto lerp = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s) -> Eigen::Vector2d {
    return a + s * (b - a);
  };
  const int k = phase.index;
  if (phase.single) {
    if (k < p.steps) return lerp(heelIn(k), toe(k), std::min(phase.tau / p.heel_rise, 1.0));
    return lerp(heelIn(k), support(k), phase.tau);
  }
  if (phase.blending) {
    if (k == 1) return lerp(support(0), heelIn(1), phase.tau);
    // At heel strike the landing heel takes load at once: the ZMP jumps kHeelStrikeLoad of the way.
    if (k <= p.steps) return lerp(toe(k - 1), heelIn(k), kHeelStrikeLoad + (1.0 - kHeelStrikeLoad) * phase.tau);
    return lerp(support(p.steps), support(p.steps + 1), phase.tau);
  }
  return support(k);
}

}  // namespace armswing::gait
