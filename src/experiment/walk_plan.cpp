// Planning a walk: standing pose, gait parameters, the dry run and the multibody ZMP correction.
#include "experiment/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "experiment/standing_pose.hpp"
#include "gait/support_polygon.hpp"

namespace armswing::experiment {

namespace {

// Dry-run passes that refine the planned ZMP for flat feet: each moves the cart-table ZMP itself
// (shiftCartTableZmp), so two bring both presets' CoP errors below those of four fixed-point passes.
constexpr int kZmpCorrectionIterations = 2;
// Iterations on the plan alone (no dry run) that solve for the offsets moving the cart-table ZMP.
// More would chase the one-sample CoP jump at each lift-off further (larger offsets there), and the
// coarse dry run would then part from the tick-by-tick one by more than 3 mm at that jump.
constexpr int kCartTableIterations = 4;
// Offset of the probe plan that measures sample 1's sensitivity to sample 0's offset, m (the plan
// is linear in the offsets, so any size gives it).
constexpr double kSensitivityProbe_m = 1e-3;
// Rolling feet take more passes: each correction is bounded, so they converge more slowly, and a
// plan that only just fits the support polygon still falls at 1.2 m/s.
constexpr int kRollingZmpCorrectionIterations = 8;
// Largest correction of the planned ZMP per pass and axis for rolling feet, m.
constexpr double kMaxRollingCorrection_m = 0.05;

// Swing-leg ZMP gain (s²). The swing leg, accelerating with its sole, shifts the whole-body ZMP
// by −Σ m_i δz_i ẍ_i/(M g) + L̇_y/(M g). Modelled as a rigid leg pivoting about the hip: its COM
// moves with the fraction f = |hip→leg COM|/|hip→sole| of the sole's acceleration a at depth
// δz below the whole-body COM, and it spins at α = a/|hip→sole| with pitch inertia I about its
// own COM. Per unit sole acceleration: (m_leg f δz + I/|hip→sole|)/(M g).
double swingZmpGain(const mjModel* m, const mjData* d) {
  const int thigh = mj_name2id(m, mjOBJ_BODY, "thigh_l");
  const int sole = mj_name2id(m, mjOBJ_SITE, armswing::model::names::kSoleSiteL);
  const Eigen::Vector3d p_hip = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * thigh);
  const Eigen::Vector3d p_leg = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * thigh);
  const Eigen::Vector3d p_sole = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * sole);
  const Eigen::Vector3d p_com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com);
  const double leg_length = (p_sole - p_hip).norm();
  const double f = (p_leg - p_hip).norm() / leg_length;
  // Pitch (W y) inertia of the leg's bodies about the leg COM.
  double I_yy = 0.0;
  for (int b = thigh; b < m->nbody && (b == thigh || m->body_parentid[b] >= thigh); ++b) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
    const Eigen::Vector3d I_principal = Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b);
    const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b) - p_leg;
    I_yy += (R * I_principal.asDiagonal() * R.transpose())(1, 1) + m->body_mass[b] * (r.x() * r.x() + r.z() * r.z());
  }
  const double m_leg = m->body_subtreemass[thigh];
  return (m_leg * f * (p_com.z() - p_leg.z()) + I_yy / leg_length) /
         (m->body_subtreemass[0] * -m->opt.gravity[2]);
}

// A plastic impact of the contacts `contacts` at the state `robot` was updated to: their points
// stop, v⁺ = v − A⁻¹J_cᵀ(J_c A⁻¹J_cᵀ)⁻¹J_c v (n). The dry runs' ideal contacts constrain only
// accelerations, so a contact that starts moving would otherwise keep its velocity.
void plasticImpact(const robot::RobotView& robot, const wbc::ContactSet& contacts, std::vector<double>& v) {
  const int n = robot.nv();
  int rows = 0;
  for (const wbc::Contact& c : contacts) rows += wbc::contactRows(c.type);
  Eigen::MatrixXd Jc(rows, n), J6(6, n), AinvJcT(n, rows);
  Eigen::VectorXd bias(rows);
  for (int i = 0, row = 0; i < 2; row += wbc::contactRows(contacts[i].type), ++i) {
    if (contacts[i].type != wbc::ContactType::None)
      wbc::contactJacobian(robot, contacts[i], J6, Jc.middleRows(row, wbc::contactRows(contacts[i].type)),
                           bias.segment(row, wbc::contactRows(contacts[i].type)));
  }
  robot.solveA(AinvJcT, Jc.transpose());
  Eigen::Map<Eigen::VectorXd> v_W(v.data(), n);
  const Eigen::VectorXd impulse = (Jc * AinvJcT).ldlt().solve(Jc * v_W);
  v_W -= AinvJcT * impulse;
}

// One controller evaluation of a dry run: the predicted whole-body CoP against the reference ZMP.
class DryRunEvaluator {
 public:
  // Evaluates the controller along `plan` on `rig`, filling `check`.
  DryRunEvaluator(const gait::GaitPlan& plan, const DryRunRig& rig, PlanCheck& check)
      : plan_(plan), rig_(rig), check_(check) {}

  // q̈ (n) of the controller at the state (q, v) and time t (s) into `qdd`; false, with
  // check.failure set, if the controller failed. Rolling feet: a sole that lands or comes down
  // flat first stops in a plastic impact (v changes). Every plan_dt the predicted CoP is sampled.
  bool operator()(const std::vector<double>& q, std::vector<double>& v, double t, Eigen::VectorXd& qdd) {
    rig_.robot.update(q.data(), v.data());
    const gait::GaitSample& sample = rig_.fill(plan_, t);
    if (plan_.params().foot_roll && !first_ && sample.contacts != contacts_before_) {
      plasticImpact(rig_.robot, rig_.reference.contacts, v);
      rig_.robot.update(q.data(), v.data());
    }
    first_ = false;
    contacts_before_ = sample.contacts;
    const wbc::ControlResult& res = rig_.controller.compute(rig_.reference);
    if (res.status != wbc::ControlStatus::Ok) {
      check_.failure = std::string(controlStatusText(res.status)) + " at t = " + std::to_string(t) + " s";
      return false;
    }
    if (static_cast<double>(error_.size()) * plan_.params().plan_dt <= t + 1e-9) sampleCop(sample, res, t);
    rig_.controller.predictAcceleration(rig_.reference.contacts, res.tau, qdd);
    return true;
  }

  // Predicted CoP − reference ZMP every plan_dt so far (W, m), and its largest norm.
  std::vector<Eigen::Vector2d>& error() { return error_; }
  double errorMax() const { return error_max_; }

 private:
  // Samples the predicted whole-body CoP and how far it lies outside the soles that the schedule
  // puts on the ground.
  void sampleCop(const gait::GaitSample& sample, const wbc::ControlResult& res, double t) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), mo = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector2d> corners;
    for (int foot = 0; foot < 2; ++foot) {
      const int site = rig_.sole_sites[foot];
      const Eigen::Vector3d p = rig_.robot.p_W_site(site);
      const Eigen::Vector3d fi = res.wrench_pred[foot].head<3>();
      f += fi;
      mo += res.wrench_pred[foot].tail<3>() + p.cross(fi);
      const gait::FootPhase phase = sample.contacts.foot[foot];
      if (phase == gait::FootPhase::None) continue;
      // The flat sole's corners; on a heel or toe edge that edge's two ends, where the pitched
      // sole touches the floor.
      const Eigen::Matrix3d R = rig_.robot.R_W_site(site);
      if (phase == gait::FootPhase::Flat) {
        const std::vector<Eigen::Vector2d> c =
            gait::soleCorners(p.head<2>(), R.col(0).head<2>(), rig_.foot_length_m, rig_.foot_width_m);
        corners.insert(corners.end(), c.begin(), c.end());
      } else {
        const double toward = phase == gait::FootPhase::Toe ? 0.5 : -0.5;
        const Eigen::Vector3d edge = p + toward * rig_.foot_length_m * R.col(0);
        for (double side : {0.5, -0.5}) corners.push_back((edge + side * rig_.foot_width_m * R.col(1)).head<2>());
      }
    }
    const Eigen::Vector2d cop(-mo.y() / f.z(), mo.x() / f.z());
    error_.push_back(cop - sample.p_W_zmp);
    // A CoP that is not finite (no vertical load) is infinitely wrong, not silently skipped.
    const double inf = std::numeric_limits<double>::infinity();
    error_max_ = cop.allFinite() ? std::max(error_max_, error_.back().norm()) : inf;
    const double outside = cop.allFinite() ? gait::distanceOutsideHull(cop, corners) : inf;
    if (outside > check_.cop_outside_max_m) {
      check_.cop_outside_max_m = outside;
      check_.t_outside_max = t;
      check_.contacts_at_max = sample.contacts;
      check_.step_at_max = sample.step_index;
    }
  }

  // The plan dry-run, the rig it runs on, and the check it fills.
  const gait::GaitPlan& plan_;
  const DryRunRig& rig_;
  PlanCheck& check_;
  // CoP − ZMP_ref samples (W, m) and the largest norm so far (m).
  std::vector<Eigen::Vector2d> error_;
  double error_max_ = 0.0;
  // True before the first evaluation; the contact schedule of the last one.
  bool first_ = true;
  gait::ContactSchedule contacts_before_;
};

// Ticks of one coarse dry-run step: two plan samples (2 plan_dt) when plan_dt is a whole number of
// ticks, else 1 (every step a tick).
int coarseStride(double plan_dt_s, double timestep_s) {
  const long per_sample = std::lround(plan_dt_s / timestep_s);
  const bool whole = per_sample >= 1 && std::abs(per_sample * timestep_s - plan_dt_s) < 1e-9 * plan_dt_s;
  return whole ? static_cast<int>(2 * per_sample) : 1;
}

}  // namespace

void shiftCartTableZmp(gait::GaitParams& gp, const gait::GaitPlan& plan, const std::vector<Eigen::Vector2d>& error) {
  const double z_over_g_s2 = gp.com_height / gp.gravity_mps2;
  const auto cartTableZmp = [&](const gait::GaitPlan& p, std::size_t k, gait::GaitSample& s) {
    p.sample(static_cast<double>(k) * gp.plan_dt, s);
    return Eigen::Vector2d(s.p_W_com - z_over_g_s2 * s.a_W_com);
  };
  gait::GaitSample s;
  std::vector<Eigen::Vector2d> target(error.size());
  for (std::size_t k = 0; k < error.size(); ++k) target[k] = cartTableZmp(plan, k, s) - error[k];
  if (error.size() < 2) return;
  for (int it = 0; it < kCartTableIterations; ++it) {
    const gait::GaitPlan trial(gp);
    for (std::size_t k = 1; k < error.size(); ++k) gp.zmp_offset[k] += target[k] - cartTableZmp(trial, k, s);
  }
  // Sample 1's cart-table ZMP is the first jerk's, which sample 0's input sets most and which the
  // later offsets move as the preview looks ahead: left to sample 1's own offset, the corrected
  // plans started off their target by 3-10 mm. Sample 0's offset then takes sample 1 to its
  // target in one step, with the sensitivity d(sample 1)/d(offset 0) (the same on both axes, and
  // exact from one probe plan: the COM plan is linear in the offsets).
  const gait::GaitPlan corrected(gp);
  gait::GaitParams probe = gp;
  probe.zmp_offset[0] += Eigen::Vector2d::Constant(kSensitivityProbe_m);
  const Eigen::Vector2d at_first = cartTableZmp(corrected, 1, s);
  const double sensitivity = (cartTableZmp(gait::GaitPlan(probe), 1, s) - at_first).x() / kSensitivityProbe_m;
  gp.zmp_offset[0] += (target[1] - at_first) / sensitivity;
}

std::vector<Eigen::Vector2d> dryRun(const gait::GaitPlan& plan, const mjtNum* qpos0, const DryRunRig& rig,
                                    PlanCheck& check, DryRunStep stepping) {
  const mjModel* m = rig.m;
  std::vector<double> q(qpos0, qpos0 + m->nq), v(m->nv, 0.0), q_mid(m->nq), v_mid(m->nv);
  Eigen::VectorXd qdd(m->nv), qdd_mid(m->nv);
  check = PlanCheck{};
  DryRunEvaluator evaluate(plan, rig, check);
  // Every evaluation on the walk's tick grid (t = tick · timestep, as the walk's own ticks).
  const double h = rig.timestep_s;
  const int ticks = static_cast<int>(std::ceil(plan.duration() / h));
  const int stride = stepping == DryRunStep::Coarse ? coarseStride(plan.params().plan_dt, h) : 1;
  gait::GaitSample probe;
  for (int k = 0; k <= ticks;) {
    const double t = k * h;
    // Ticks (semi-implicit Euler, as the simulation integrates) where a coarse step does not fit:
    // off its grid, at the plan's end, or across a contact change (an impact, a new contact set).
    bool tick = stride == 1 || k % stride != 0 || k + stride > ticks;
    if (!tick) {
      plan.sample(t, probe);
      const gait::ContactSchedule now = probe.contacts;
      for (int j = k + stride / 2; j <= k + stride && !tick; j += stride / 2) {
        plan.sample(j * h, probe);
        tick = probe.contacts != now;
      }
    }
    if (!evaluate(q, v, t, qdd)) return std::move(evaluate.error());
    if (tick) {
      for (int j = 0; j < m->nv; ++j) v[j] += h * qdd[j];
      mj_integratePos(m, q.data(), v.data(), h);
      k += 1;
      continue;
    }
    // Explicit midpoint over two plan samples: the half-step state, q̈ there, then the whole step
    // with the midpoint's q̇ and q̈ (second order, so the coarse step keeps the CoP error).
    const double step = stride * h;
    q_mid = q;
    mj_integratePos(m, q_mid.data(), v.data(), 0.5 * step);
    for (int j = 0; j < m->nv; ++j) v_mid[j] = v[j] + 0.5 * step * qdd[j];
    if (!evaluate(q_mid, v_mid, (k + stride / 2) * h, qdd_mid)) return std::move(evaluate.error());
    mj_integratePos(m, q.data(), v_mid.data(), step);
    for (int j = 0; j < m->nv; ++j) v[j] += step * qdd_mid[j];
    k += stride;
  }
  check.cop_error_max_m = evaluate.errorMax();
  return std::move(evaluate.error());
}

namespace {

// The left leg's geometry on the standing model `d` (feet flat, pelvis upright).
gait::LegGeometry legGeometry(const mjModel* m, const mjData* d, const Eigen::Vector2d& p_W_com, int sole_site) {
  namespace names = armswing::model::names;
  const auto at = [&](const char* body) {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * mj_name2id(m, mjOBJ_BODY, body)));
  };
  const int thigh = mj_name2id(m, mjOBJ_BODY, "thigh_l");
  const Eigen::Vector3d p_pelvis = at(names::kPelvis), p_hip = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * thigh),
                        p_knee = at("shank_l"), p_ankle = at(names::kFootL);
  gait::LegGeometry g;
  g.thigh_m = (p_knee - p_hip).norm();
  g.shank_m = (p_ankle - p_knee).norm();
  g.hip_half_width_m = std::abs(p_hip.y() - p_pelvis.y());
  g.p_com_to_pelvis = p_pelvis.head<2>() - p_W_com;
  const Eigen::Vector3d p_leg_com = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * thigh);
  g.leg_com_weight = m->body_subtreemass[thigh] / m->body_subtreemass[0] * (p_leg_com - p_hip).norm() /
                     (p_ankle - p_hip).norm();
  g.p_sole_to_ankle = p_ankle - Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * sole_site);
  g.z_W_pelvis_stand = p_pelvis.z();
  return g;
}

}  // namespace

double pelvisLeadAtToeOff(GaitType type) { return type == GaitType::Static ? 1.0 : 0.75; }

double standForWalk(const Config& config, const model::HumanModel& human, const ArmCondition& arms, const mjModel* m,
                    mjData* d) {
  // Quiet standing: feet at ±width/2, knees bent to the configured leg extension, and low enough
  // that the rear knee keeps 3% of its length in reserve at toe-off, when the pelvis is a step
  // length (static: the COM is over the front foot) or about 0.75 of one (dynamic: it lags)
  // ahead of the rear foot.
  const double reach = 0.97 * human.leg_length_m;
  const double half_step = pelvisLeadAtToeOff(config.gait.type) * config.gait.step_length;
  const double extended = config.gait.leg_extension * human.leg_length_m;
  const double z_pelvis =
      human.ankle_height_m + (config.gait.feet == FootKind::Roll
                                  ? extended
                                  : std::min(extended, std::sqrt(reach * reach - half_step * half_step)));
  StandingTarget target{Eigen::Vector3d(0, 0.5 * config.gait.step_width, 0),
                        Eigen::Vector3d(0, -0.5 * config.gait.step_width, 0), z_pelvis};
  for (int i = 0; i < m->nu; ++i) d->qpos[robot::kBaseQposDim + i] = human.joints[i].nominal_rad;
  arms.poseArms(m, d->qpos);
  const double residual = solveStandingPose(m, d, target);
  if (residual > 1e-6) {
    throw ConfigError("gait.leg_extension: value '" + std::to_string(config.gait.leg_extension) +
                      "' gives no standing pose with feet " + std::to_string(config.gait.step_width) +
                      " m apart (residual " + std::to_string(residual) + "); allowed: a smaller extension or width");
  }
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);
  return z_pelvis;
}

gait::GaitParams gaitParams(const Config::Gait& gait, const model::HumanModel& human, const mjModel* m,
                            const mjData* d, const robot::RobotView& robot, const std::array<int, 2>& sole_sites) {
  // The keys' fields (and the plan's own defaults for the rest) as the config holds them.
  gait::GaitParams g = gait;
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  g.foot_roll = gait.feet == FootKind::Roll;
  g.foot_length = human.foot_length_m;
  g.heel_strike_pitch = gait.heel_strike_deg * kDegToRad;
  g.toe_off_pitch = gait.toe_off_deg * kDegToRad;
  const Eigen::Vector3d p_com = robot.p_W_com();
  g.hip_from_legs = gait.hip_height == HipHeight::Legs;
  if (g.hip_from_legs) {
    g.legs = legGeometry(m, d, p_com.head<2>(), sole_sites[0]);
    g.legs.knee_flex_rad = gait.knee_flex_deg * kDegToRad;
  }
  g.com_height = p_com.z();
  g.gravity_mps2 = -m->opt.gravity[2];
  g.p_W_soleL0 = robot.p_W_site(sole_sites[0]);
  g.p_W_soleR0 = robot.p_W_site(sole_sites[1]);
  g.p_W_com0 = p_com.head<2>();
  g.swing_zmp_gain = swingZmpGain(m, d);
  return g;
}

CorrectedPlan correctPlan(std::unique_ptr<gait::GaitPlan> first, const mjtNum* qpos0,
                          const DryRunRig& rig) {
  // The dry runs leave the foot moment free, so every foot-moment condition walks the same plan.
  // A dry run that stops early counts as an infinite error, so it is never kept as "better".
  CorrectedPlan out{std::move(first), PlanCheck{}};
  gait::GaitParams gp = out.plan->params();
  gait::GaitParams best = gp;
  const int passes = gp.foot_roll ? kRollingZmpCorrectionIterations : kZmpCorrectionIterations;
  for (int iter = 0; iter <= passes; ++iter) {
    PlanCheck check;
    const std::vector<Eigen::Vector2d> error = dryRun(*out.plan, qpos0, rig, check, DryRunStep::Coarse);
    if (iter > 0 && !(check.cop_error_max_m < out.check.cop_error_max_m)) {
      out.plan = std::make_unique<gait::GaitPlan>(best);
      break;
    }
    out.check = check;
    best = gp;
    // Nothing to correct by once the dry run stopped or its CoP error is not finite.
    if (iter == passes || !std::isfinite(check.cop_error_max_m)) break;
    gp.zmp_offset.resize(error.size(), Eigen::Vector2d::Zero());
    if (!gp.foot_roll) {
      shiftCartTableZmp(gp, *out.plan, error);
    } else {
      // Rolling feet: a landing's impact spikes the predicted CoP for an instant; it is no error
      // the plan can correct, so each correction is bounded (and moves the preview's input, not
      // the cart-table ZMP, which would chase those spikes).
      for (size_t k = 0; k < error.size(); ++k)
        gp.zmp_offset[k] -= error[k].cwiseMax(-kMaxRollingCorrection_m).cwiseMin(kMaxRollingCorrection_m);
    }
    out.plan = std::make_unique<gait::GaitPlan>(gp);
  }
  // A plan the coarse dry runs find infeasible (stopped, or a CoP off the soles) is judged again
  // tick by tick, so that a verdict that stops the walk, and its reason, never rest on the coarse
  // integration (near a fall the two part ways).
  if (!out.check.failure.empty() || out.check.cop_outside_max_m > kPlanCopTolerance) {
    dryRun(*out.plan, qpos0, rig, out.check, DryRunStep::Tick);
  }
  return out;
}

std::string planInfeasibility(const PlanCheck& c, const gait::GaitParams& g) {
  char what[200];
  std::snprintf(what, sizeof what, "steps of %.3f m every %.3f s (gait.step_length, gait.half_period)", g.step_length,
                g.half_period);
  if (!c.failure.empty()) {
    return std::string("the plan cannot be walked: with ") + what + " the controller's dry run of it stopped: " +
           c.failure + ". Choose shorter steps or a longer half period, or pass --force to walk it anyway";
  }
  if (c.cop_outside_max_m <= kPlanCopTolerance) return "";
  char msg[600];
  std::snprintf(msg, sizeof msg,
                "the plan cannot be walked: %s need a centre of pressure %.3f m outside the %s at t = %.3f s "
                "(step %d; the dry run of the plan, ideal contacts); allowed: %.3f m. Choose shorter steps or a longer "
                "half period, or pass --force to walk it anyway",
                what, c.cop_outside_max_m,
                c.contacts_at_max.bothFeet() ? "two soles' support polygon" : "stance sole",
                c.t_outside_max, c.step_at_max, kPlanCopTolerance);
  return msg;
}

const char* controlStatusText(wbc::ControlStatus s) {
  switch (s) {
    case wbc::ControlStatus::Ok: return "ok";
    case wbc::ControlStatus::SingularContact: return "singular contact space (Λ_c or Φ)";
    case wbc::ControlStatus::SingularTask: return "singular task inertia (Λ*)";
    case wbc::ControlStatus::NonFinite: return "non-finite torque";
  }
  return "unknown controller status";
}

}  // namespace armswing::experiment
