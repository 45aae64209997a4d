// Walking plan: footsteps, timing, COM reference (static shift or ZMP preview) and swing-foot
// trajectories. Pure Eigen; no MuJoCo. World frame W: x forward, y left, z up, SI units.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace armswing::gait {

// What one foot does at an instant: in the air, on its heel edge, flat on its sole, or on its toe
// edge.
enum class FootPhase { None, Heel, Flat, Toe };

// The contact schedule at one instant: each foot's phase, [left, right].
struct ContactSchedule {
  std::array<FootPhase, 2> foot{FootPhase::Flat, FootPhase::Flat};
  // The one foot on the ground (0 left, 1 right), or −1 when both or neither are.
  int stanceFoot() const noexcept {
    const bool l = foot[0] != FootPhase::None, r = foot[1] != FootPhase::None;
    return l == r ? -1 : (l ? 0 : 1);
  }
  // True when both feet are on the ground.
  bool bothFeet() const noexcept { return foot[0] != FootPhase::None && foot[1] != FootPhase::None; }
};

// Same phases for both feet.
inline bool operator==(const ContactSchedule& a, const ContactSchedule& b) { return a.foot == b.foot; }
inline bool operator!=(const ContactSchedule& a, const ContactSchedule& b) { return !(a == b); }

// "none" | "heel" | "flat" | "toe".
const char* toString(FootPhase phase) noexcept;

// The legs' geometry that sets the hip height (GaitParams::hip_from_legs), standing model, m.
struct LegGeometry {
  // Thigh (hip to knee) and shank (knee to ankle) joint-centre distances, m.
  double thigh_m = 0.42, shank_m = 0.43;
  // Lateral distance of each hip joint centre from the pelvis origin, m.
  double hip_half_width_m = 0.09;
  // Pelvis origin (the hip joints' height) minus the whole-body COM when standing, horizontal, W, m.
  Eigen::Vector2d p_com_to_pelvis = Eigen::Vector2d::Zero();
  // One leg's mass over the body's, times how far along hip → ankle its COM lies (0..1): how much
  // a foot moved ahead moves the whole-body COM ahead of the pelvis, per metre.
  double leg_com_weight = 0.0;
  // Ankle joint centre from the sole centre, in the foot frame (x toe-ward, z up), m.
  Eigen::Vector3d p_sole_to_ankle{-0.07, 0.0, 0.08};
  // Knee flexion the legs keep where they reach furthest, rad.
  double knee_flex_rad = 0.17;
  // Knee flexion of a leg on its toe at toe-off, rad (it bends as the heel rises, as people's do).
  double knee_flex_toe_off_rad = 0.52;
  // Standing pelvis-origin height, W z, m: the hip-height plan never rises above it.
  double z_W_pelvis_stand = 0.9;
};

// Everything that defines a walk. The defaults are the walk's: the run configuration holds this
// struct for its gait.* keys and checks their user-facing ranges before a plan is built.
struct GaitParams {
  // Number of swing phases; the last one is a closing step that brings the feet side by side.
  int steps = 8;
  // Forward advance of each foot placement over the previous one, m.
  double step_length = 0.3;
  // Lateral distance between the two feet's sole centres, m.
  double step_width = 0.18;
  // One step: double support plus single support, s.
  double half_period = 2.0;
  // Fraction of half_period spent in double support (0..1).
  double double_support_ratio = 0.4;
  // Peak lift of the swing sole above its start/end height, m.
  double swing_height = 0.05;
  // COM height used by the ZMP cart-table model, m.
  double com_height = 0.9;
  // |g| of the model the plan is for (the cart-table model's gravity), m/s².
  double gravity_mps2 = 9.81;
  // Quiet standing before the first step, s (at least preview_time, so the COM can start from
  // rest).
  double stand_time = 2.0;
  // Quiet standing after the last step, s.
  double rest_time = 1.5;
  // Sampling period of the precomputed COM trajectory (also the preview-control period), s.
  double plan_dt = 0.005;
  // Preview horizon of the ZMP controller, s.
  double preview_time = 1.6;
  // Initial sole-centre positions of the left and right foot, W, m.
  Eigen::Vector3d p_W_soleL0{0.0, 0.09, 0.0};
  Eigen::Vector3d p_W_soleR0{0.0, -0.09, 0.0};
  // Initial horizontal COM, W, m (usually the midpoint of the feet).
  Eigen::Vector2d p_W_com0{0.0, 0.0};
  // Swing-leg correction of the planned ZMP, s²: the cart-table ZMP is planned at
  // ZMP_ref − gain·a_swing, cancelling the CoP shift the swing leg's own acceleration causes.
  double swing_zmp_gain = 0.0;
  // Further correction of the planned (cart-table) ZMP, W, m, sampled every plan_dt from t = 0
  // (missing samples count as zero): the cart-table ZMP is planned at ZMP_ref + offset. Callers
  // fill it from a whole-body dry run, so the multibody CoP lands on ZMP_ref.
  std::vector<Eigen::Vector2d> zmp_offset;
  // True: the right foot swings first.
  bool right_foot_first = true;
  // Feet that roll: heel strike with the sole toe-up, foot flat, heel rise and toe-off, with the
  // reference ZMP running from heel to toe under each stance foot. False: the paper's flat feet,
  // which land and lift level.
  bool foot_roll = false;
  // Sole length, heel edge to toe edge, m; the sole centre is midway (foot_roll only).
  double foot_length = 0.26;
  // Sole pitch at heel strike, toe up, rad (foot_roll only).
  double heel_strike_pitch = 0.26;
  // Sole pitch at toe-off, toe down, rad, as a positive angle (foot_roll only).
  double toe_off_pitch = 0.52;
  // Fraction of single support after which the stance heel rises (foot_roll only). People's heel
  // rises at about 31 % of the gait cycle, half-way through single support (12-50 %).
  double heel_rise = 0.55;
  // Fraction of double support the landed foot spends on its heel before it is flat (foot_roll).
  double heel_contact = 0.7;
  // How far ahead of the heel edge the reference ZMP enters a flat sole, in sole lengths.
  double heel_zmp_margin = 0.25;
  // Hip height from the legs: the pelvis height is planned as high as every foot on the ground (and
  // the swing foot as it comes down to land) lets its leg reach with the knee bent to
  // legs.knee_flex_rad, smoothed so it never exceeds that reach. False: no hip-height plan.
  bool hip_from_legs = false;
  // The legs' geometry (hip_from_legs only).
  LegGeometry legs;
};

// One planned foot placement.
struct Footstep {
  // 1-based step index.
  int index;
  // True if the left foot is the one placed (swing foot of this step).
  bool left;
  // Sole-centre position at landing, W, m.
  Eigen::Vector3d p_W_sole;
  // Start and end of this step's swing (single support), s.
  double t_liftoff;
  double t_touchdown;
};

// The plan evaluated at one instant. Plain data; filling it does not allocate.
struct GaitSample {
  // Contact schedule at t (the paper's walks: flat soles, the swing foot in the air).
  ContactSchedule contacts;
  // 0 before the first step, k during step k (its double and single support), steps+1 at rest.
  int step_index = 0;
  // Horizontal COM reference: position (m), velocity (m/s), acceleration (m/s^2), W.
  Eigen::Vector2d p_W_com = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_W_com = Eigen::Vector2d::Zero();
  Eigen::Vector2d a_W_com = Eigen::Vector2d::Zero();
  // Reference ZMP (where the CoP should be), W, m.
  Eigen::Vector2d p_W_zmp = Eigen::Vector2d::Zero();
  // Swing sole-centre reference (valid in single support), W: m, m/s, m/s^2.
  Eigen::Vector3d p_W_swing = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W_swing = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W_swing = Eigen::Vector3d::Zero();
  // Where each sole should be now (stance feet: their placement; swing foot: p_W_swing), W, m.
  Eigen::Vector3d p_W_soleL = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_soleR = Eigen::Vector3d::Zero();
  // The point each foot's load passes through, [left, right], W, m: the sole centre when flat (or
  // in the air), the centre of its heel or toe edge while it rolls on that edge.
  std::array<Eigen::Vector2d, 2> p_W_load{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  // Sole pitch to the floor per foot [left, right], toe up +, rad, and its first two time
  // derivatives (rad/s, rad/s²). Zero for flat feet.
  std::array<double, 2> pitch{0.0, 0.0}, pitch_rate{0.0, 0.0}, pitch_acc{0.0, 0.0};
  // Pelvis-origin height the legs allow (hip_from_legs), W z: m, m/s, m/s²; zero otherwise.
  double z_W_hip = 0.0, vz_W_hip = 0.0, az_W_hip = 0.0;
};

// A precomputed walk. Build once (allocates), then sample every tick (does not allocate).
class GaitPlan {
 public:
  // Builds the plan; throws std::invalid_argument naming the bad parameter.
  explicit GaitPlan(const GaitParams& params);

  // Evaluates the plan at time t (s). t < 0 is quiet standing; t > duration() is rest.
  void sample(double t, GaitSample& out) const noexcept;

  // Total planned time: stand, all steps, final double support and rest, s.
  double duration() const noexcept;

  // Planned forward travel of the COM from start to rest, m.
  double plannedDistance() const noexcept;

  // The footsteps, in order.
  const std::vector<Footstep>& footsteps() const noexcept;

  // The parameters the plan was built from.
  const GaitParams& params() const noexcept;

 private:
  // Where an instant falls in the timeline.
  struct Phase {
    // Step index (0 standing, k during step k, steps+1 final double support and rest); also the
    // index of the support point the COM/ZMP rests on or blends towards.
    int index;
    // True in a double-support phase that blends from support point index-1 to index.
    bool blending;
    // True in single support (swing) of step index.
    bool single;
    // Fraction of the current double- or single-support phase, 0..1 (0 otherwise).
    double tau;
  };
  // The phase at time t (s), 0 <= t <= duration().
  Phase phaseAt(double t) const noexcept;
  // Reference ZMP (linear blends between support points), W, m.
  Eigen::Vector2d zmpReference(const Phase& phase) const noexcept;
  // Feet at a phase: support, sole references and the swing trajectory.
  void feetAt(const Phase& phase, GaitSample& out) const noexcept;
  // The paper's flat feet at a phase: both flat, the swing sole in the air and level.
  void flatFeetAt(const Phase& phase, GaitSample& out) const noexcept;
  // Rolling feet (foot_roll) at a phase: each foot's heel, flat or toe phase and sole pitch, the
  // swing sole moving from its toe-off pose to its heel-strike pose, and the load points.
  void rollingFeetAt(const Phase& phase, GaitSample& out) const noexcept;
  // Reference ZMP of rolling feet: heel to toe under each stance sole, toe to heel between them.
  Eigen::Vector2d rollingZmpReference(const Phase& phase) const noexcept;
  // The swing sole's reference at swing phase tau (0..1) from p_W_start to p_W_end: min-jerk advance
  // lifted by the swing bump, leaving with velocity v_W_start (W, m/s) and arriving at rest, into
  // out.p/v/a_W_swing. drop_done < 1: the height change from start to end is a min-jerk blend over
  // the first drop_done of the swing instead of following the advance (the bump is unchanged).
  void swingSole(const Eigen::Vector3d& p_W_start, const Eigen::Vector3d& p_W_end,
                 const Eigen::Vector3d& v_W_start, double tau, GaitSample& out,
                 double drop_done = 1.0) const noexcept;
  // Pitch of the swing sole at the liftoff and touchdown of step k (1-based), toe up +, rad.
  double liftoffPitch(int k) const noexcept;
  double touchdownPitch(int k) const noexcept;
  // COM at t (s) from the stored samples (exact constant-jerk interpolation).
  void comAt(double t, GaitSample& out) const noexcept;
  // Plans the hip height from the legs (hip_from_legs) on the COM samples.
  void planHipHeight();
  // Hip height at t (s) from its samples (linear between them).
  void hipAt(double t, GaitSample& out) const noexcept;

  GaitParams params_;
  std::vector<Footstep> footsteps_;
  // Per step k (stored at k-1): stance sole, and swing sole before liftoff, W, m.
  std::vector<Eigen::Vector3d> p_W_stance_, p_W_liftoff_;
  // Support point i = 0..steps+1: initial COM, step k's stance sole centre, final feet midpoint.
  // The COM (static) and ZMP (dynamic) rest on these and blend between them in double support.
  std::vector<Eigen::Vector2d> p_W_support_;
  // Double- and single-support durations of one step, s.
  double ds_time_ = 0.0;
  double ss_time_ = 0.0;
  // Horizontal COM samples every plan_dt: position, velocity, acceleration, W.
  std::vector<Eigen::Vector2d> com_p_, com_v_, com_a_;
  // Hip-height samples every plan_dt (hip_from_legs): position, velocity, acceleration, W z.
  std::vector<double> hip_z_, hip_v_, hip_a_;
  double duration_ = 0.0;
};

}  // namespace armswing::gait
