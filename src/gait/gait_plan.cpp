// Walking plan: validation, footsteps, timeline, swing trajectories and the COM reference.
#include "gait/gait_plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "gait/profiles.hpp"
#include "gait/zmp_preview.hpp"

namespace armswing::gait {

namespace {

// Upper bound on the stored COM samples (dynamic gait), to catch absurd plan_dt / durations.
constexpr double kMaxSamples = 1e7;

// Throws std::invalid_argument "GaitPlan: GaitParams::field = value, need allowed" unless ok. A
// programming-error guard: user input is range-checked (with its key and source) by the run
// configuration before any plan is built.
void require(bool ok, const char* field, double value, const char* allowed) {
  if (ok) return;
  std::ostringstream message;
  message << "GaitPlan: GaitParams::" << field << " = " << value << ", need " << allowed
          << " (a caller's bug: parameters are checked before planning)";
  throw std::invalid_argument(message.str());
}

// Throws std::invalid_argument unless every coordinate of v is finite.
void requireFinite(const Eigen::Ref<const Eigen::VectorXd>& v, const char* field) {
  if (v.allFinite()) return;
  throw std::invalid_argument(std::string("GaitPlan: GaitParams::") + field + " must be finite");
}

// Checks the invariants the plan's arithmetic needs; the message names the GaitParams field.
void validate(const GaitParams& p) {
  require(p.steps >= 2, "steps", p.steps, "integer >= 2");
  require(p.step_length >= 0.0 && std::isfinite(p.step_length), "step_length", p.step_length,
          ">= 0 m");
  require(p.step_width > 0.0 && std::isfinite(p.step_width), "step_width", p.step_width, "> 0 m");
  require(p.half_period > 0.0 && std::isfinite(p.half_period), "half_period", p.half_period,
          "> 0 s");
  require(p.double_support_ratio > 0.0 && p.double_support_ratio < 1.0, "double_support_ratio",
          p.double_support_ratio, "(0, 1), exclusive");
  require(p.swing_height >= 0.0 && std::isfinite(p.swing_height), "swing_height",
          p.swing_height, ">= 0 m");
  require(p.gravity_mps2 > 0.0 && std::isfinite(p.gravity_mps2), "gravity_mps2", p.gravity_mps2,
          "(0, inf)");
  require(p.com_height > 0.0 && std::isfinite(p.com_height), "com_height", p.com_height, "> 0 m");
  require(p.stand_time >= 0.0 && std::isfinite(p.stand_time), "stand_time", p.stand_time,
          ">= 0 s");
  require(p.rest_time >= 0.0 && std::isfinite(p.rest_time), "rest_time", p.rest_time, ">= 0 s");
  require(p.plan_dt > 0.0 && std::isfinite(p.plan_dt), "plan_dt", p.plan_dt, "> 0 s");
  require(p.preview_time >= 0.0 && std::isfinite(p.preview_time), "preview_time",
          p.preview_time, ">= 0 s");
  if (p.foot_roll) {
    require(p.foot_length > 0.0 && std::isfinite(p.foot_length), "foot_length", p.foot_length, "> 0 m");
    require(p.heel_strike_pitch >= 0.0 && p.heel_strike_pitch <= 1.0, "heel_strike_pitch", p.heel_strike_pitch,
            "[0, 1] rad");
    require(p.toe_off_pitch >= 0.0 && p.toe_off_pitch <= 1.2, "toe_off_pitch", p.toe_off_pitch, "[0, 1.2] rad");
    require(p.heel_rise > 0.0 && p.heel_rise < 1.0, "heel_rise", p.heel_rise, "(0, 1), exclusive");
    require(p.heel_contact > 0.0 && p.heel_contact < 1.0, "heel_contact", p.heel_contact, "(0, 1), exclusive");
    require(p.heel_zmp_margin >= 0.0 && p.heel_zmp_margin < 0.5, "heel_zmp_margin", p.heel_zmp_margin,
            "[0, 0.5)");
  }
  requireFinite(p.p_W_soleL0, "p_W_soleL0");
  requireFinite(p.p_W_soleR0, "p_W_soleR0");
  requireFinite(p.p_W_com0, "p_W_com0");
}

}  // namespace

const char* toString(FootPhase phase) noexcept {
  switch (phase) {
    case FootPhase::None: return "none";
    case FootPhase::Heel: return "heel";
    case FootPhase::Flat: return "flat";
    case FootPhase::Toe: return "toe";
  }
  return "unknown";
}

GaitPlan::GaitPlan(const GaitParams& params) : params_(params) {
  validate(params_);
  const GaitParams& p = params_;
  ds_time_ = p.double_support_ratio * p.half_period;
  ss_time_ = p.half_period - ds_time_;
  duration_ = p.stand_time + p.steps * p.half_period + ds_time_ + p.rest_time;

  // Footsteps: placements at x0 + k * step_length, the last one beside the stance foot; each
  // foot keeps its side at +-step_width/2 about the initial midline and its initial sole z.
  const double x0_m = 0.5 * (p.p_W_soleL0.x() + p.p_W_soleR0.x());
  const double y_mid_m = 0.5 * (p.p_W_soleL0.y() + p.p_W_soleR0.y());
  Eigen::Vector3d p_W_soleL = p.p_W_soleL0;
  Eigen::Vector3d p_W_soleR = p.p_W_soleR0;
  p_W_support_.push_back(p.p_W_com0);
  for (int k = 1; k <= p.steps; ++k) {
    const bool left = p.right_foot_first ? (k % 2 == 0) : (k % 2 == 1);
    const int advance = k < p.steps ? k : p.steps - 1;
    Eigen::Vector3d& p_W_swing = left ? p_W_soleL : p_W_soleR;
    const Eigen::Vector3d& p_W_stance = left ? p_W_soleR : p_W_soleL;
    p_W_liftoff_.push_back(p_W_swing);
    p_W_stance_.push_back(p_W_stance);
    p_W_support_.push_back(p_W_stance.head<2>());
    const Eigen::Vector3d p_W_land(x0_m + advance * p.step_length,
                                   y_mid_m + (left ? 0.5 : -0.5) * p.step_width,
                                   left ? p.p_W_soleL0.z() : p.p_W_soleR0.z());
    const double t_liftoff = p.stand_time + (k - 1) * p.half_period + ds_time_;
    footsteps_.push_back({k, left, p_W_land, t_liftoff, t_liftoff + ss_time_});
    p_W_swing = p_W_land;
  }
  p_W_support_.push_back(0.5 * (p_W_soleL + p_W_soleR).head<2>());

  // Run the ZMP preview controller from rest at p_W_com0 over the whole plan.
  const double n_samples_real = std::ceil(duration_ / p.plan_dt - 1e-9) + 1.0;
  const double n_preview_real = std::round(p.preview_time / p.plan_dt);
  require(n_samples_real + n_preview_real <= kMaxSamples, "plan_dt", p.plan_dt,
          "large enough for at most 1e7 samples over the plan and preview_time");
  const int n_samples = static_cast<int>(n_samples_real);
  const int n_preview = static_cast<int>(n_preview_real);
  const ZmpPreview preview(p.com_height, p.gravity_mps2, p.plan_dt, n_preview);
  std::vector<double> zmp_x_m, zmp_y_m;
  zmp_x_m.reserve(static_cast<std::size_t>(n_samples + n_preview));
  zmp_y_m.reserve(static_cast<std::size_t>(n_samples + n_preview));
  GaitSample feet;
  for (int k = 0; k < n_samples + n_preview; ++k) {
    const Phase phase = phaseAt(std::min(k * p.plan_dt, duration_));
    feetAt(phase, feet);
    Eigen::Vector2d p_W_zmp = zmpReference(phase) - p.swing_zmp_gain * feet.a_W_swing.head<2>();
    if (static_cast<std::size_t>(k) < p.zmp_offset.size()) p_W_zmp += p.zmp_offset[static_cast<std::size_t>(k)];
    zmp_x_m.push_back(p_W_zmp.x());
    zmp_y_m.push_back(p_W_zmp.y());
  }
  const std::vector<Eigen::Vector3d> x_states = preview.run(p.p_W_com0.x(), zmp_x_m, n_samples);
  const std::vector<Eigen::Vector3d> y_states = preview.run(p.p_W_com0.y(), zmp_y_m, n_samples);
  com_p_.resize(static_cast<std::size_t>(n_samples));
  com_v_.resize(static_cast<std::size_t>(n_samples));
  com_a_.resize(static_cast<std::size_t>(n_samples));
  for (std::size_t k = 0; k < com_p_.size(); ++k) {
    com_p_[k] = {x_states[k](0), y_states[k](0)};
    com_v_[k] = {x_states[k](1), y_states[k](1)};
    com_a_[k] = {x_states[k](2), y_states[k](2)};
  }
  if (p.hip_from_legs) planHipHeight();
}

GaitPlan::Phase GaitPlan::phaseAt(double t) const noexcept {
  const GaitParams& p = params_;
  if (t < p.stand_time) return {0, false, false, 0.0};
  const double t_walk = t - p.stand_time;
  if (t_walk < p.steps * p.half_period) {
    const int k = std::clamp(static_cast<int>(t_walk / p.half_period), 0, p.steps - 1) + 1;
    const double t_in_step = t_walk - (k - 1) * p.half_period;
    if (t_in_step < ds_time_) return {k, true, false, std::max(t_in_step, 0.0) / ds_time_};
    return {k, false, true, std::min((t_in_step - ds_time_) / ss_time_, 1.0)};
  }
  const double t_final = t_walk - p.steps * p.half_period;
  if (t_final < ds_time_) return {p.steps + 1, true, false, t_final / ds_time_};
  return {p.steps + 1, false, false, 0.0};
}

Eigen::Vector2d GaitPlan::zmpReference(const Phase& phase) const noexcept {
  if (params_.foot_roll) return rollingZmpReference(phase);
  const Eigen::Vector2d& p_W_to = p_W_support_[static_cast<std::size_t>(phase.index)];
  if (!phase.blending) return p_W_to;
  const Eigen::Vector2d& p_W_from = p_W_support_[static_cast<std::size_t>(phase.index - 1)];
  return p_W_from + phase.tau * (p_W_to - p_W_from);
}

void GaitPlan::comAt(double t, GaitSample& out) const noexcept {
  // Between samples the jerk is constant (that is the discrete model), so position is cubic,
  // velocity quadratic and acceleration linear, each consistent with the others.
  const double dt = params_.plan_dt;
  const int last = static_cast<int>(com_p_.size()) - 2;
  const int k = std::clamp(static_cast<int>(t / dt), 0, last);
  const auto i = static_cast<std::size_t>(k);
  const double tau = t - k * dt;
  const Eigen::Vector2d jerk = (com_a_[i + 1] - com_a_[i]) / dt;
  out.p_W_com = com_p_[i] + tau * com_v_[i] + (tau * tau / 2.0) * com_a_[i] +
                (tau * tau * tau / 6.0) * jerk;
  out.v_W_com = com_v_[i] + tau * com_a_[i] + (tau * tau / 2.0) * jerk;
  out.a_W_com = com_a_[i] + tau * jerk;
}

void GaitPlan::feetAt(const Phase& phase, GaitSample& out) const noexcept {
  if (params_.foot_roll) {
    rollingFeetAt(phase, out);
    return;
  }
  flatFeetAt(phase, out);
  out.p_W_load = {out.p_W_soleL.head<2>(), out.p_W_soleR.head<2>()};
}

void GaitPlan::flatFeetAt(const Phase& phase, GaitSample& out) const noexcept {
  const int steps = params_.steps;
  out.step_index = phase.index;
  out.contacts.foot = {FootPhase::Flat, FootPhase::Flat};
  out.v_W_swing.setZero();
  out.a_W_swing.setZero();

  // Feet: standing on the initial soles, walking on step k's soles, resting on the final ones.
  if (phase.index == 0) {
    out.p_W_soleL = params_.p_W_soleL0;
    out.p_W_soleR = params_.p_W_soleR0;
    out.p_W_swing = p_W_liftoff_.front();
    return;
  }
  const bool resting = phase.index > steps;
  const auto i = static_cast<std::size_t>(resting ? steps - 1 : phase.index - 1);
  const Footstep& step = footsteps_[i];
  const Eigen::Vector3d& p_W_stance = p_W_stance_[i];
  out.p_W_swing = resting ? step.p_W_sole : p_W_liftoff_[i];
  if (phase.single) {
    out.contacts.foot[step.left ? 0 : 1] = FootPhase::None;
    swingSole(p_W_liftoff_[i], step.p_W_sole, Eigen::Vector3d::Zero(), phase.tau, out);
  }
  out.p_W_soleL = step.left ? out.p_W_swing : p_W_stance;
  out.p_W_soleR = step.left ? p_W_stance : out.p_W_swing;
}

void GaitPlan::swingSole(const Eigen::Vector3d& p_W_start, const Eigen::Vector3d& p_W_end,
                         const Eigen::Vector3d& v_W_start, double tau, GaitSample& out,
                         double drop_done) const noexcept {
  const Eigen::Vector3d delta_W = p_W_end - p_W_start;
  const double ss = ss_time_;
  const Eigen::Vector3d dtau_W_start = v_W_start * ss;  // the start velocity per unit tau
  const Profile s = swingAdvance(tau);
  const Profile b = swingBump(tau);
  const Profile g = launch(tau);
  const double h = params_.swing_height;
  out.p_W_swing = p_W_start + s.value * delta_W;
  out.v_W_swing = delta_W * (s.d_dtau / ss);
  out.a_W_swing = delta_W * (s.d2_dtau2 / (ss * ss));
  if (drop_done < 1.0) {
    const Profile d = minJerk(tau / drop_done);
    out.p_W_swing.z() = p_W_start.z() + d.value * delta_W.z();
    out.v_W_swing.z() = delta_W.z() * d.d_dtau / drop_done / ss;
    out.a_W_swing.z() = delta_W.z() * d.d2_dtau2 / (drop_done * drop_done) / (ss * ss);
  }
  out.p_W_swing.z() += h * b.value;
  out.v_W_swing.z() += h * b.d_dtau / ss;
  out.a_W_swing.z() += h * b.d2_dtau2 / (ss * ss);
  if (v_W_start.isZero()) return;  // flat feet leave from rest (bit for bit as without the launch)
  out.p_W_swing += g.value * dtau_W_start;
  out.v_W_swing += dtau_W_start * (g.d_dtau / ss);
  out.a_W_swing += dtau_W_start * (g.d2_dtau2 / (ss * ss));
}

void GaitPlan::sample(double t, GaitSample& out) const noexcept {
  const bool beyond_end = t > duration_;
  const double t_s = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, duration_);
  const Phase phase = phaseAt(t_s);
  feetAt(phase, out);
  comAt(t_s, out);
  out.p_W_zmp = zmpReference(phase);
  hipAt(t_s, out);
  if (beyond_end) {
    out.v_W_com.setZero();
    out.a_W_com.setZero();
  }
}

double GaitPlan::duration() const noexcept { return duration_; }

double GaitPlan::plannedDistance() const noexcept {
  return p_W_support_.back().x() - params_.p_W_com0.x();
}

const std::vector<Footstep>& GaitPlan::footsteps() const noexcept { return footsteps_; }

const GaitParams& GaitPlan::params() const noexcept { return params_; }

}  // namespace armswing::gait
