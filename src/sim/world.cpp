#include "sim/world.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/human_model.hpp"

namespace armswing::sim {

namespace {

// Id of a named object, or a MujocoError naming what is missing.
int requireId(const mjModel* m, int type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw MujocoError(std::string("model has no ") + mju_type2Str(type) + " named '" + name + "'");
  return id;
}

}  // namespace

double WorldOptions::feetFriction() const {
  return patch_friction > 0.0 ? std::min(friction, patch_friction) : friction;
}

World::World(ModelPtr model, const WorldOptions& options) : model_(std::move(model)) {
  namespace names = armswing::model::names;
  mjModel* m = model_.get();
  sole_site_ = {requireId(m, mjOBJ_SITE, names::kSoleSiteL), requireId(m, mjOBJ_SITE, names::kSoleSiteR)};
  foot_geom_ = {requireId(m, mjOBJ_GEOM, names::kFootGeomL), requireId(m, mjOBJ_GEOM, names::kFootGeomR)};
  floor_geom_ = requireId(m, mjOBJ_GEOM, names::kFloorGeom);
  pelvis_body_ = requireId(m, mjOBJ_BODY, names::kPelvis);
  m->opt.timestep = options.timestep;
  // Stiff, non-creeping friction: elliptic cones, friction impedance above the normal one, and
  // MuJoCo's no-slip post-solve (soft friction otherwise lets a loaded foot creep by mm/s).
  m->opt.cone = mjCONE_ELLIPTIC;
  m->opt.impratio = 10;
  m->opt.noslip_iterations = 10;
  // MuJoCo mixes the two geoms' friction by taking the maximum: the feet get the lowest ground
  // friction, so the floor's and the patch's own values decide.
  ground_geoms_ = {floor_geom_, requireId(m, mjOBJ_GEOM, names::kFloorBeforeGeom),
                   requireId(m, mjOBJ_GEOM, names::kFloorPatchGeom), requireId(m, mjOBJ_GEOM, names::kFloorAfterGeom)};
  for (int g : ground_geoms_) m->geom_friction[3 * g] = options.friction;
  if (options.patch_friction > 0.0) {
    // The plane gives way to three abutting boxes whose tops are the floor: x < start, the patch
    // [start, start + length], and beyond. A foot across a seam touches both sides.
    constexpr double kHalfThickness = 0.05, kHalfWidth = 50.0, kFar = 100.0;
    m->geom_pos[3 * floor_geom_ + 2] = -2 * kFar;
    m->geom_sameframe[floor_geom_] = 0;  // compiled at the body origin: make MuJoCo use geom_pos
    const double edges[4] = {options.patch_start - kFar, options.patch_start,
                             options.patch_start + options.patch_length, options.patch_start + options.patch_length + kFar};
    for (int i = 0; i < 3; ++i) {
      const int g = ground_geoms_[1 + i];
      const double half = 0.5 * (edges[i + 1] - edges[i]);
      m->geom_pos[3 * g] = edges[i] + half;
      m->geom_pos[3 * g + 1] = 0.0;
      m->geom_pos[3 * g + 2] = -kHalfThickness;
      m->geom_size[3 * g] = half;
      m->geom_size[3 * g + 1] = kHalfWidth;
      m->geom_size[3 * g + 2] = kHalfThickness;
      m->geom_rbound[g] = std::sqrt(half * half + kHalfWidth * kHalfWidth + kHalfThickness * kHalfThickness);
      m->geom_sameframe[g] = 0;
    }
    m->geom_friction[3 * ground_geoms_[2]] = options.patch_friction;
  }
  feet_friction_ = options.feetFriction();
  for (int g : foot_geom_) m->geom_friction[3 * g] = feet_friction_;
  data_.reset(mj_makeData(m));
  mj_forward(m, data_.get());
}

bool World::runChecked(void (*stage)(const mjModel*, mjData*), std::string& error) {
  mjData* d = data_.get();
  const double t = d->time;
  const auto bad = [d] {
    return d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
           d->warning[mjWARN_BADCTRL].number;
  };
  const int bad_before = bad();
  stage(model_.get(), d);
  if (bad() != bad_before) {
    error = "MuJoCo found the state unstable (bad qpos/qvel/qacc/ctrl) at t = " + std::to_string(t) + " s";
    return false;
  }
  return true;
}

bool World::step(const Eigen::VectorXd& tau, std::string& error) {
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = tau[i];
  return runChecked(mj_step, error);
}

bool World::beginStep(std::string& error) {
  // The split step integrates with Euler whatever the option says; the model asks for Euler.
  if (model_->opt.integrator != mjINT_EULER) throw std::logic_error("World::beginStep: the model's integrator is not Euler");
  return runChecked(mj_step1, error);
}

bool World::finishStep(const Eigen::VectorXd& tau, std::string& error) {
  for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = tau[i];
  return runChecked(mj_step2, error);
}

std::array<FootWrench, 2> World::measureFeet() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::array<FootWrench, 2> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    int foot = -1;
    double sign = 1.0;
    for (int f = 0; f < 2; ++f) {
      // The contact force acts on geom2 along the normal (from geom1 to geom2).
      if (con.geom2 == foot_geom_[f]) foot = f, sign = 1.0;
      if (con.geom1 == foot_geom_[f]) foot = f, sign = -1.0;
    }
    if (foot < 0) continue;
    mjtNum f_con[6];
    mj_contactForce(m, d, i, f_con);
    // Contact frame rows: normal, tangent 1, tangent 2.
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
    const Eigen::Vector3d f_W = sign * frame.transpose() * Eigen::Vector3d(f_con[0], f_con[1], f_con[2]);
    const Eigen::Vector3d t_W = sign * frame.transpose() * Eigen::Vector3d(con.dim >= 4 ? f_con[3] : 0.0,
                                                                           con.dim >= 6 ? f_con[4] : 0.0,
                                                                           con.dim >= 6 ? f_con[5] : 0.0);
    const Eigen::Vector3d o = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * sole_site_[foot]);
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(con.pos);
    out[foot].f_W += f_W;
    out[foot].m_W_sole += (p - o).cross(f_W) + t_W;
    out[foot].contacts += 1;
  }
  for (int f = 0; f < 2; ++f) {
    FootWrench& w = out[f];
    const Eigen::Vector3d o = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * sole_site_[f]);
    w.p_W_cop = o;
    if (w.f_W.z() > 1e-6) {
      // CoP on the plane z = o_z: moment about it has no horizontal part from the normal force.
      const Eigen::Vector3d r(-w.m_W_sole.y() / w.f_W.z(), w.m_W_sole.x() / w.f_W.z(), 0.0);
      w.p_W_cop = o + r;
    }
    const Eigen::Vector3d r = w.p_W_cop - o;
    w.m_z_free = w.m_W_sole.z() - r.cross(w.f_W).z();
  }
  return out;
}

int World::activeJointLimits() const {
  const mjData* d = data_.get();
  int count = 0;
  for (int i = 0; i < d->nefc; ++i) count += d->efc_type[i] == mjCNSTR_LIMIT_JOINT && d->efc_force[i] != 0.0;
  return count;
}

FallCheck World::checkFall(double z_ref_pelvis, double max_drop_m) const {
  const mjData* d = data_.get();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    const auto ground = [&](int g) { return std::find(ground_geoms_.begin(), ground_geoms_.end(), g) != ground_geoms_.end(); };
    const int other = ground(con.geom1) ? con.geom2 : (ground(con.geom2) ? con.geom1 : -1);
    if (other < 0 || other == foot_geom_[0] || other == foot_geom_[1]) continue;
    const char* name = mj_id2name(model_.get(), mjOBJ_GEOM, other);
    const int body = model_->geom_bodyid[other];
    const char* body_name = mj_id2name(model_.get(), mjOBJ_BODY, body);
    return {true, std::string("body '") + (body_name ? body_name : "?") + "' (geom '" + (name ? name : "?") +
                      "') touched the floor"};
  }
  const double z = d->xpos[3 * pelvis_body_ + 2];
  if (z < z_ref_pelvis - max_drop_m) {
    return {true, "pelvis dropped " + std::to_string(z_ref_pelvis - z) + " m below its reference"};
  }
  return {};
}

}  // namespace armswing::sim
