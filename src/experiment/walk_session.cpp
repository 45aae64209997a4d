// One walk: building it from a config (planning is walk_plan.cpp) and stepping it tick by tick.
#include "experiment/walk_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "experiment/foot_moment_policy.hpp"
#include "experiment/plan_cache.hpp"

namespace armswing::experiment {

namespace {

// qpos address of a named joint; throws if the model lacks it.
int jointQposAddress(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_JOINT, name);
  if (id < 0) throw sim::MujocoError(std::string("model has no joint '") + name + "'");
  return m->jnt_qposadr[id];
}

// Yaw of a rotation about W z, rad.
double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

WalkSession::WalkSession(const Config& config, const std::string& plan_cache_dir)
    : config_(config), human_(model::buildHumanModel(config.body)) {
  namespace names = armswing::model::names;
  world_ = std::make_unique<sim::World>(
      sim::loadModelFromString(human_.mjcf),
      sim::WorldOptions{config.ground.friction, config.sim.timestep, config.ground.patch_friction,
                        config.ground.patch_start, config.ground.patch_length});
  const mjModel* m = world_->model();
  mjData* d = world_->data();

  arms_ = std::make_unique<ArmCondition>(config.arms.task, config.arms.amplitude_deg, m);
  z_pelvis_ref_ = standForWalk(config, human_, *arms_, m, d);
  robot_ = std::make_unique<robot::RobotView>(m);
  robot_->update(d->qpos, d->qvel);
  const std::array<int, 2>& soles = world_->soleSites();
  auto first_plan = std::make_unique<gait::GaitPlan>(gaitParams(config.gait, human_, m, d, *robot_, soles));
  com_start_ = robot_->p_W_com().head<2>();
  end_time_ = first_plan->duration();
  setUpPush(m);
  buildController(m, d);

  qpos_stand_.assign(d->qpos, d->qpos + m->nq);
  const std::string cache_key = plan_cache_dir.empty() ? std::string() : planCacheKey(config);
  const std::optional<CachedPlan> cached = cache_key.empty() ? std::nullopt : loadCachedPlan(plan_cache_dir, cache_key);
  if (cached) {
    gait::GaitParams params = first_plan->params();
    params.zmp_offset = cached->zmp_offset;
    walk_plan_ = std::make_unique<gait::GaitPlan>(params);
    plan_check_ = cached->check;
    plan_from_cache_ = true;
  } else {
    CorrectedPlan corrected = correctPlan(std::move(first_plan), d->qpos, dryRunRig());
    walk_plan_ = std::move(corrected.plan);
    plan_check_ = corrected.check;
    if (!cache_key.empty()) storeCachedPlan(plan_cache_dir, cache_key, {walk_plan_->params().zmp_offset, plan_check_});
  }
  plan_ = walk_plan_.get();
  robot_->update(d->qpos, d->qvel);

  configureController(true);

  qadr_shoulder_ = {jointQposAddress(m, "shoulder_flex_l"), jointQposAddress(m, "shoulder_flex_r")};
  qadr_hip_ = {jointQposAddress(m, "hip_flex_l"), jointQposAddress(m, "hip_flex_r")};
  foot_body_ = {mj_name2id(m, mjOBJ_BODY, names::kFootL), mj_name2id(m, mjOBJ_BODY, names::kFootR)};
  hand_body_ = {mj_name2id(m, mjOBJ_BODY, names::kHandL), mj_name2id(m, mjOBJ_BODY, names::kHandR)};
  if (hand_body_[0] < 0 || hand_body_[1] < 0) throw sim::MujocoError("the model has no hand_l / hand_r body");
  angle_probe_ = BodyAngleProbe(m);
  momentum_probe_ = AngularMomentumProbe(m);
}

double TickRecord::momentZAtContact(int foot, bool predicted) const {
  const Eigen::Vector3d& d = d_W_contact_site[static_cast<std::size_t>(foot)];
  const sim::FootWrench& meas = wrench_meas[static_cast<std::size_t>(foot)];
  const Eigen::Matrix<double, 6, 1>& pred = wrench_pred[static_cast<std::size_t>(foot)];
  const Eigen::Vector3d f = predicted ? Eigen::Vector3d(pred.head<3>()) : meas.f_W;
  const double m_z_sole = predicted ? pred[wbc::kWrenchRowMomentZ] : meas.m_W_sole.z();
  return m_z_sole - (d.x() * f.y() - d.y() * f.x());
}

DryRunRig WalkSession::dryRunRig() {
  // Planning dry-runs the controller along candidate plans through this walk's own fillReference.
  FillReference fill = [this](const gait::GaitPlan& plan, double t) -> const gait::GaitSample& {
    plan_ = &plan;
    fillReference(t);
    return sample_;
  };
  return DryRunRig{world_->model(), *robot_, *controller_, ref_, std::move(fill), world_->soleSites(),
                   human_.foot_length_m, human_.foot_width_m, config_.sim.timestep};
}

void WalkSession::configureController(bool walking) {
  // Planning leaves the foot moment free, so every foot-moment condition walks the same plan.
  controller_->setFootMomentPolicy(walking ? footMomentPolicy(config_.control, human_.foot_width_m, world_->feetFriction()) : wbc::FootMomentPolicy{});
  // Arm joints with their own posture stiffness (critically damped) while walking.
  for (std::size_t i = 0; i < human_.joints.size(); ++i) {
    const double kp = armPostureKp(config_.control, human_.joints[i].name);
    if (kp < 0.0) continue;
    if (walking) {
      controller_->setJointPostureGains(static_cast<int>(i), kp, 2.0 * std::sqrt(kp));
    } else {
      controller_->setJointPostureGains(static_cast<int>(i), config_.control.posture_kp, config_.control.posture_kd);
    }
  }
}

PlanCheck WalkSession::dryRunPlan(DryRunStep stepping) {
  configureController(false);
  PlanCheck check;
  dryRun(*walk_plan_, qpos_stand_.data(), dryRunRig(), check, stepping);
  configureController(true);
  plan_ = walk_plan_.get();
  robot_->update(world_->data()->qpos, world_->data()->qvel);
  return check;
}

void WalkSession::setUpPush(const mjModel* m) {
  if (config_.perturb.force <= 0.0) return;
  if (config_.perturb.time >= end_time_) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "perturb.time: value '%g' is not during the walk, which ends at %.3f s; allowed: [0, %.3f)",
                  config_.perturb.time, end_time_, end_time_);
    throw ConfigError(msg);
  }
  push_body_ = mj_name2id(m, mjOBJ_BODY, toString(config_.perturb.body).c_str());
  Eigen::Vector3d unit = Eigen::Vector3d::Zero();
  switch (config_.perturb.direction) {
    case PushDirection::Forward: unit = Eigen::Vector3d::UnitX(); break;
    case PushDirection::Back: unit = -Eigen::Vector3d::UnitX(); break;
    case PushDirection::Left: unit = Eigen::Vector3d::UnitY(); break;
    case PushDirection::Right: unit = -Eigen::Vector3d::UnitY(); break;
  }
  f_W_push_ = config_.perturb.force * unit;
}

void WalkSession::buildController(const mjModel* m, const mjData* d) {
  frames_ = walkFrames(m);
  Eigen::VectorXd q_nominal(m->nu), torque_limit(m->nu), range_margin(m->nu);
  for (int i = 0; i < m->nu; ++i) {
    q_nominal[i] = d->qpos[robot::kBaseQposDim + i];
    torque_limit[i] = human_.joints[i].torque_limit_Nm;
    // The arms are in no task: keep them 0.25 rad (14°) off their range limits.
    const std::string& name = human_.joints[i].name;
    range_margin[i] = name.rfind("shoulder_", 0) == 0 || name.rfind("elbow_", 0) == 0 ? kArmRangeMargin : 0.0;
  }
  const wbc::Gains gains{config_.control.task_kp, config_.control.task_kd, config_.control.posture_kp,
                         config_.control.posture_kd};
  std::vector<wbc::TaskSpec> tasks = walkTasks(frames_, config_.control.chest_yaw == ChestYaw::Free);
  arms_->addTasks(m, d, frames_, tasks);
  controller_ = std::make_unique<wbc::WholeBodyController>(*robot_, std::move(tasks), allContactSets(frames_),
                                                           frames_.sole_site, q_nominal, torque_limit, range_margin,
                                                           gains);
  ref_ = controller_->makeReference();
  com_reentry_ = std::make_unique<ComReentry>(m->nv);
  // Orientation targets: the upright starting orientation.
  holds_.R_W_pelvis = robot_->R_W_body(frames_.pelvis);
  holds_.R_W_torso = robot_->R_W_body(frames_.torso);
  holds_.R_W_head = robot_->R_W_body(frames_.head);
  holds_.z_W_pelvis = robot_->p_W_body(frames_.pelvis).z();
  holds_.hip_from_legs = config_.gait.hip_height == HipHeight::Legs;
}

WalkSession::~WalkSession() = default;

void WalkSession::fillReference(double t) {
  plan_->sample(t, sample_);
  fillWalkTargets(sample_, holds_, frames_, ref_);
  com_reentry_->apply(t, *robot_, controller_->tasks()[kTaskComX], kTaskComX, ref_);
  arms_->fillTargets(t, *plan_, ref_);
}

SessionStatus WalkSession::tick() {
  if (status_ != SessionStatus::Running) return status_;
  mjData* d = world_->data();
  const double t = d->time;
  sim_time_ = t;
  if (!Eigen::Map<const Eigen::VectorXd>(d->qpos, world_->model()->nq).allFinite() ||
      !Eigen::Map<const Eigen::VectorXd>(d->qvel, world_->model()->nv).allFinite()) {
    status_ = SessionStatus::Failed;
    reason_ = "non-finite state at t = " + std::to_string(t) + " s";
    return status_;
  }
  // The physics step's first half computes the kinematics, COM, mass matrix and its factor for
  // this state; the controller's view takes them from there instead of computing them again.
  if (!world_->beginStep(reason_)) {
    status_ = SessionStatus::Failed;
    return status_;
  }
  robot_->updateFromStep(d);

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
  r.contacts = sample_.contacts;
  r.step_index = sample_.step_index;
  r.p_W_com = robot_->p_W_com();
  r.p_W_com_ref = sample_.p_W_com;
  r.p_W_zmp_ref = sample_.p_W_zmp;
  for (int f = 0; f < 2; ++f) {
    r.p_W_sole[f] = robot_->p_W_site(world_->soleSites()[f]);
    const gait::FootPhase phase = sample_.contacts.foot[f];
    const bool edge = phase == gait::FootPhase::Heel || phase == gait::FootPhase::Toe;
    r.d_W_contact_site[f].setZero();
    if (edge) r.d_W_contact_site[f] = robot_->p_W_site(contactOf(phase, frames_, f).site) - r.p_W_sole[f];
    r.yaw_foot[f] = yawOf(robot_->R_W_body(foot_body_[f]));
    r.shoulder_flex[f] = d->qpos[qadr_shoulder_[f]];
    r.hip_flex[f] = d->qpos[qadr_hip_[f]];
    r.wrench_pred[f] = res.wrench_pred[f];
    r.p_W_hand[f] = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * hand_body_[f]);
  }
  r.z_W_pelvis = d->qpos[2];
  angle_probe_.measure(*robot_, r.angles);
  momentum_probe_.measure(*robot_, r.h_z);
  r.control = &res;

  // The push, at the body's centre of mass (MuJoCo's xfrc_applied acts there), over
  // [perturb.time, perturb.time + perturb.duration).
  if (push_body_ >= 0) {
    const bool pushing = t >= config_.perturb.time && t < config_.perturb.time + config_.perturb.duration;
    r.f_W_push = pushing ? f_W_push_ : Eigen::Vector3d::Zero();
    Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * push_body_) = r.f_W_push;
  }
  if (!world_->finishStep(res.tau, reason_)) {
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
