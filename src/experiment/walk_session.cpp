#include "experiment/walk_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "experiment/foot_moment_policy.hpp"
#include "experiment/standing_pose.hpp"
#include "gait/support_polygon.hpp"

namespace armswing::experiment {

namespace {

// gait/ and wbc/ each name the contact schedule; they agree by value.
wbc::Support toWbc(gait::Support s) {
  switch (s) {
    case gait::Support::Left: return wbc::Support::Left;
    case gait::Support::Right: return wbc::Support::Right;
    default: return wbc::Support::Double;
  }
}

// qpos address of a named joint; throws if the model lacks it.
int jointQposAddress(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  if (id < 0) throw sim::MujocoError(std::string("model has no joint '") + name + "'");
  return m->jnt_qposadr[id];
}

// The controller's status in words.
const char* controlStatusText(wbc::ControlStatus s) {
  switch (s) {
    case wbc::ControlStatus::Ok: return "ok";
    case wbc::ControlStatus::SingularContact: return "singular contact space (Λ_c or Φ)";
    case wbc::ControlStatus::SingularTask: return "singular task inertia (Λ*)";
    case wbc::ControlStatus::NonFinite: return "non-finite torque";
  }
  return "unknown controller status";
}

// Yaw of a rotation about W z, rad.
double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// The gait parameters a config asks for, given where the feet and COM start.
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

// `gravity`: the model's |g|, m/s².
gait::GaitParams gaitParams(const Config& c, const Eigen::Vector3d& p_L, const Eigen::Vector3d& p_R,
                            const Eigen::Vector3d& p_com, double gravity) {
  // The keys' fields (and the plan's own defaults for the rest) as the config holds them.
  gait::GaitParams g = c.gait;
  g.com_height = p_com.z();
  g.gravity_mps2 = gravity;
  g.p_W_soleL0 = p_L;
  g.p_W_soleR0 = p_R;
  g.p_W_com0 = p_com.head<2>();
  return g;
}

}  // namespace

WalkSession::WalkSession(const Config& config) : config_(config), human_(model::buildHumanModel(config.body)) {
  namespace names = armswing::model::names;
  world_ = std::make_unique<sim::World>(
      sim::loadModelFromString(human_.mjcf),
      sim::WorldOptions{config.ground.friction, config.sim.timestep, config.ground.patch_friction,
                        config.ground.patch_start, config.ground.patch_length});
  const mjModel* m = world_->model();
  mjData* d = world_->data();

  // Quiet standing: feet at ±width/2, knees bent to the configured leg extension, and low enough
  // that the rear knee keeps 3% of its length in reserve at toe-off, when the pelvis is a step
  // length (static: the COM is over the front foot) or about 0.75 of one (dynamic: it lags)
  // ahead of the rear foot.
  const double reach = 0.97 * human_.leg_length_m;
  const double half_step = (config.gait.type == GaitType::Static ? 1.0 : 0.75) * config.gait.step_length;
  z_pelvis_ref_ = human_.ankle_height_m + std::min(config.gait.leg_extension * human_.leg_length_m,
                                                   std::sqrt(reach * reach - half_step * half_step));
  StandingTarget target{Eigen::Vector3d(0, 0.5 * config.gait.step_width, 0),
                        Eigen::Vector3d(0, -0.5 * config.gait.step_width, 0), z_pelvis_ref_};
  for (int i = 0; i < m->nu; ++i) d->qpos[robot::kBaseQposDim + i] = human_.joints[i].nominal_rad;
  const double residual = solveStandingPose(m, d, target);
  if (residual > 1e-6) {
    throw ConfigError("gait.leg_extension: value '" + std::to_string(config.gait.leg_extension) +
                      "' gives no standing pose with feet " + std::to_string(config.gait.step_width) +
                      " m apart (residual " + std::to_string(residual) + "); allowed: a smaller extension or width");
  }
  mju_zero(d->qvel, m->nv);
  mj_forward(m, d);

  robot_ = std::make_unique<robot::RobotView>(m);
  robot_->update(d->qpos, d->qvel);
  const std::array<int, 2>& soles = world_->soleSites();
  gait::GaitParams gp = gaitParams(config, robot_->p_W_site(soles[0]), robot_->p_W_site(soles[1]), robot_->p_W_com(),
                                   -m->opt.gravity[2]);
  gp.swing_zmp_gain = swingZmpGain(m, d);
  plan_ = std::make_unique<gait::GaitPlan>(gp);
  com_start_ = robot_->p_W_com().head<2>();
  com_height_ = robot_->p_W_com().z();
  end_time_ = plan_->duration();
  if (config.perturb.force > 0.0) {
    if (config.perturb.time >= end_time_) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "perturb.time: value '%g' is not during the walk, which ends at %.3f s; allowed: [0, %.3f)",
                    config.perturb.time, end_time_, end_time_);
      throw ConfigError(msg);
    }
    push_body_ = mj_name2id(m, mjOBJ_BODY, toString(config.perturb.body).c_str());
    Eigen::Vector3d unit = Eigen::Vector3d::Zero();
    switch (config.perturb.direction) {
      case PushDirection::Forward: unit = Eigen::Vector3d::UnitX(); break;
      case PushDirection::Back: unit = -Eigen::Vector3d::UnitX(); break;
      case PushDirection::Left: unit = Eigen::Vector3d::UnitY(); break;
      case PushDirection::Right: unit = -Eigen::Vector3d::UnitY(); break;
    }
    f_W_push_ = config.perturb.force * unit;
  }

  wbc::FrameIds ids{{soles[0], soles[1]},
                    mj_name2id(m, mjOBJ_BODY, names::kPelvis),
                    mj_name2id(m, mjOBJ_BODY, names::kTorso),
                    mj_name2id(m, mjOBJ_BODY, names::kHead)};
  Eigen::VectorXd q_nominal(m->nu), torque_limit(m->nu), range_margin(m->nu);
  for (int i = 0; i < m->nu; ++i) {
    q_nominal[i] = d->qpos[robot::kBaseQposDim + i];
    torque_limit[i] = human_.joints[i].torque_limit_Nm;
    // The arms are in no task: keep them 0.25 rad (14°) off their range limits.
    const std::string& name = human_.joints[i].name;
    range_margin[i] = name.rfind("shoulder_", 0) == 0 || name.rfind("elbow_", 0) == 0 ? kArmRangeMargin : 0.0;
  }
  const wbc::Gains gains{config.control.task_kp, config.control.task_kd, config.control.posture_kp,
                         config.control.posture_kd};
  controller_ = std::make_unique<wbc::WholeBodyController>(*robot_, ids, q_nominal, torque_limit, range_margin, gains);
  // Orientation targets: the upright starting orientation.
  ref_.R_W_pelvis = robot_->R_W_body(ids.pelvis);
  ref_.R_W_torso = robot_->R_W_body(ids.torso);
  ref_.R_W_head = robot_->R_W_body(ids.head);
  ref_.z_W_pelvis = robot_->p_W_body(ids.pelvis).z();
  ref_.R_W_swing = Eigen::Matrix3d::Identity();

  // Multibody ZMP correction: dry-run the controller on its own model, and move the planned
  // cart-table ZMP by the CoP error it predicts, until the whole-body CoP follows ZMP_ref. Every
  // corrected plan is dry-run again; one that makes the error larger is not kept. The dry runs
  // leave the foot moment free, so every foot-moment condition walks the same plan.
  // A dry run that stops early counts as an infinite error, so it is never kept as "better".
  gait::GaitParams best = gp;
  for (int iter = 0; iter <= kZmpCorrectionIterations; ++iter) {
    PlanCheck check;
    const std::vector<Eigen::Vector2d> error = dryRun(d->qpos, check);
    if (iter > 0 && !(check.cop_error_max_m < plan_check_.cop_error_max_m)) {
      plan_ = std::make_unique<gait::GaitPlan>(best);
      break;
    }
    plan_check_ = check;
    best = gp;
    // Nothing to correct by once the dry run stopped or its CoP error is not finite.
    if (iter == kZmpCorrectionIterations || !std::isfinite(check.cop_error_max_m)) break;
    gp.zmp_offset.resize(error.size(), Eigen::Vector2d::Zero());
    for (size_t k = 0; k < error.size(); ++k) gp.zmp_offset[k] -= error[k];
    plan_ = std::make_unique<gait::GaitPlan>(gp);
  }
  robot_->update(d->qpos, d->qvel);

  controller_->setFootMomentPolicy(footMomentPolicy(config.control));

  qadr_shoulder_ = {jointQposAddress(m, "shoulder_flex_l"), jointQposAddress(m, "shoulder_flex_r")};
  qadr_hip_ = {jointQposAddress(m, "hip_flex_l"), jointQposAddress(m, "hip_flex_r")};
  foot_body_ = {mj_name2id(m, mjOBJ_BODY, names::kFootL), mj_name2id(m, mjOBJ_BODY, names::kFootR)};
}

WalkSession::~WalkSession() = default;

void WalkSession::fillReference(double t) {
  plan_->sample(t, sample_);
  ref_.support = toWbc(sample_.support);
  ref_.p_W_com = sample_.p_W_com;
  ref_.v_W_com = sample_.v_W_com;
  ref_.a_W_com = sample_.a_W_com;
  ref_.p_W_swing = sample_.p_W_swing;
  ref_.v_W_swing = sample_.v_W_swing;
  ref_.a_W_swing = sample_.a_W_swing;
  {
    // Load share in double support: where the reference ZMP lies between the soles. It blends
    // from the old stance foot to the new one, so the foot about to lift carries nothing at the
    // end of double support and the one just landed carries nothing at its start.
    const Eigen::Vector2d pL = sample_.p_W_soleL.head<2>(), pR = sample_.p_W_soleR.head<2>();
    const Eigen::Vector2d LR = pL - pR;
    ref_.load_share_left = std::clamp((sample_.p_W_zmp - pR).dot(LR) / LR.squaredNorm(), 0.0, 1.0);
  }
}

std::vector<Eigen::Vector2d> WalkSession::dryRun(const mjtNum* qpos0, PlanCheck& check) {
  const mjModel* m = world_->model();
  std::vector<double> q(qpos0, qpos0 + m->nq), v(m->nv, 0.0);
  Eigen::VectorXd qdd(m->nv);
  const double dt = config_.sim.timestep, plan_dt = plan_->params().plan_dt;
  std::vector<Eigen::Vector2d> error;
  check = PlanCheck{};
  double error_max = 0.0;
  const int ticks = static_cast<int>(std::ceil(plan_->duration() / dt));
  for (int i = 0; i <= ticks; ++i) {
    const double t = i * dt;
    robot_->update(q.data(), v.data());
    fillReference(t);
    const wbc::ControlResult& res = controller_->compute(ref_);
    if (res.status != wbc::ControlStatus::Ok) {
      check.failure = std::string(controlStatusText(res.status)) + " at t = " + std::to_string(t) + " s";
      return error;
    }
    // Sample the predicted whole-body CoP every plan_dt, and how far it lies outside the soles
    // that the schedule puts on the ground.
    if (static_cast<double>(error.size()) * plan_dt <= t + 1e-9) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero(), mo = Eigen::Vector3d::Zero();
      std::vector<Eigen::Vector2d> corners;
      for (int foot = 0; foot < 2; ++foot) {
        const int site = world_->soleSites()[foot];
        const Eigen::Vector3d p = robot_->p_W_site(site);
        const Eigen::Vector3d fi = res.wrench_pred[foot].head<3>();
        f += fi;
        mo += res.wrench_pred[foot].tail<3>() + p.cross(fi);
        const bool on_ground = sample_.support == gait::Support::Double ||
                               (foot == 0) == (sample_.support == gait::Support::Left);
        if (!on_ground) continue;
        const std::vector<Eigen::Vector2d> c = gait::soleCorners(
            p.head<2>(), robot_->R_W_site(site).col(0).head<2>(), human_.foot_length_m, human_.foot_width_m);
        corners.insert(corners.end(), c.begin(), c.end());
      }
      const Eigen::Vector2d cop(-mo.y() / f.z(), mo.x() / f.z());
      error.push_back(cop - sample_.p_W_zmp);
      // A CoP that is not finite (no vertical load) is infinitely wrong, not silently skipped.
      const double inf = std::numeric_limits<double>::infinity();
      error_max = cop.allFinite() ? std::max(error_max, error.back().norm()) : inf;
      const double outside = cop.allFinite() ? gait::distanceOutsideHull(cop, corners) : inf;
      if (outside > check.cop_outside_max_m) {
        check.cop_outside_max_m = outside;
        check.t_outside_max = t;
        check.support_at_max = sample_.support;
        check.step_at_max = sample_.step_index;
      }
    }
    controller_->predictAcceleration(ref_.support, res.tau, qdd);
    for (int j = 0; j < m->nv; ++j) v[j] += dt * qdd[j];
    mj_integratePos(m, q.data(), v.data(), dt);
  }
  check.cop_error_max_m = error_max;
  return error;
}

std::string WalkSession::planInfeasibility() const {
  const PlanCheck& c = plan_check_;
  const gait::GaitParams& g = plan_->params();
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
                c.support_at_max == gait::Support::Double ? "two soles' support polygon" : "stance sole",
                c.t_outside_max, c.step_at_max, kPlanCopTolerance);
  return msg;
}

SessionStatus WalkSession::tick() {
  if (status_ != SessionStatus::Running) return status_;
  mjData* d = world_->data();
  const double t = d->time;
  sim_time_ = t;
  robot_->update(d->qpos, d->qvel);
  if (!Eigen::Map<const Eigen::VectorXd>(d->qpos, world_->model()->nq).allFinite() ||
      !Eigen::Map<const Eigen::VectorXd>(d->qvel, world_->model()->nv).allFinite()) {
    status_ = SessionStatus::Failed;
    reason_ = "non-finite state at t = " + std::to_string(t) + " s";
    return status_;
  }

  fillReference(t);
  const wbc::ControlResult& res = controller_->compute(ref_);
  if (res.status != wbc::ControlStatus::Ok) {
    status_ = SessionStatus::Failed;
    reason_ = std::string(controlStatusText(res.status)) + " at t = " + std::to_string(t) + " s";
    return status_;
  }

  // Record the pre-step state.
  TickRecord& r = record_;
  r.time = t;
  r.support = sample_.support;
  r.step_index = sample_.step_index;
  r.p_W_com = robot_->p_W_com();
  r.p_W_com_ref = sample_.p_W_com;
  r.p_W_zmp_ref = sample_.p_W_zmp;
  for (int f = 0; f < 2; ++f) {
    r.p_W_sole[f] = robot_->p_W_site(world_->soleSites()[f]);
    r.yaw_foot[f] = yawOf(robot_->R_W_body(foot_body_[f]));
    r.shoulder_flex[f] = d->qpos[qadr_shoulder_[f]];
    r.hip_flex[f] = d->qpos[qadr_hip_[f]];
    r.wrench_pred[f] = res.wrench_pred[f];
  }
  r.z_W_pelvis = d->qpos[2];
  r.control = &res;

  // The push, at the body's centre of mass (MuJoCo's xfrc_applied acts there), over
  // [perturb.time, perturb.time + perturb.duration).
  if (push_body_ >= 0) {
    const bool pushing = t >= config_.perturb.time && t < config_.perturb.time + config_.perturb.duration;
    r.f_W_push = pushing ? f_W_push_ : Eigen::Vector3d::Zero();
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * push_body_) = r.f_W_push;
  }
  if (!world_->step(res.tau, reason_)) {
    status_ = SessionStatus::Failed;
    return status_;
  }
  sim_time_ = d->time;
  r.wrench_meas = world_->measureFeet();
  r.joint_limits_active = world_->activeJointLimits();

  for (const gait::Footstep& fs : plan_->footsteps()) {
    if (fs.index == steps_completed_ + 1 && d->time >= fs.t_touchdown) steps_completed_ = fs.index;
  }
  const sim::FallCheck fall = world_->checkFall(z_pelvis_ref_);
  if (fall.fell) {
    status_ = SessionStatus::Fell;
    reason_ = fall.reason + " at t = " + std::to_string(d->time) + " s";
  } else if (d->time >= end_time_) {
    status_ = SessionStatus::Finished;
  }
  return status_;
}

}  // namespace armswing::experiment
