// Identity 7 of controller-math.md §5 and the measurement of §6: in quiet stance the simulator's
// contact wrenches carry the body's weight and agree with the controller's prediction; the
// measured foot wrench, its centre of pressure and free moment agree with MuJoCo's own constraint
// forces on the floating base; in single support of the free dynamic walk the stance foot's
// measured vertical moment is the one the controller predicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "experiment/config.hpp"
#include "experiment/walk_session.hpp"

namespace armswing {
namespace {

// A wrench on one foot: force (W, N) and moment about the sole centre (W, N·m).
struct SoleWrench {
  // Force on the foot, W, N.
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  // Moment about the sole centre, W, N·m.
  Eigen::Vector3d m_W_sole = Eigen::Vector3d::Zero();
};

// The ground's wrench on one foot by a path that shares nothing with World::measureFeet but the
// solver's efc_force: the generalized force J_efcᵀ f_efc of that foot's contact rows alone,
// read on the free joint. Its translational rows are the net force (W); its rotational rows the
// moment about the joint anchor in the root body's frame (MuJoCo's free-joint convention).
// MuJoCo's constraint Jacobian thus does the contact-frame rotation, the sign (which geom is
// pushed) and the lever arms; the test only moves the moment from the anchor to the sole centre.
SoleWrench constraintWrenchOnFoot(sim::World& world, int foot) {
  const mjModel* m = world.model();
  mjData* d = world.data();
  int free_joint = -1;
  for (int j = 0; j < m->njnt && free_joint < 0; ++j) free_joint = m->jnt_type[j] == mjJNT_FREE ? j : -1;
  if (free_joint < 0) {
    ADD_FAILURE() << "model has no free joint";
    return {};
  }
  // efc_force with every row zeroed but those of this foot's contacts.
  std::vector<mjtNum> f_efc(d->nefc, 0.0), qfrc(m->nv, 0.0);
  const int geom = world.footGeoms()[foot];
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.efc_address < 0 || (c.geom1 != geom && c.geom2 != geom)) continue;
    // Rows of one contact: dim for elliptic cones (and frictionless), 2(dim − 1) pyramid edges.
    const int rows = m->opt.cone == mjCONE_ELLIPTIC || c.dim == 1 ? c.dim : 2 * (c.dim - 1);
    for (int r = 0; r < rows; ++r) f_efc[c.efc_address + r] = d->efc_force[c.efc_address + r];
  }
  mj_mulJacTVec(m, d, qfrc.data(), f_efc.data());
  const int dof = m->jnt_dofadr[free_joint];
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_W_root(d->xmat + 9 * m->jnt_bodyid[free_joint]);
  const Eigen::Vector3d p_W_anchor = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * free_joint);
  const Eigen::Vector3d p_W_sole = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * world.soleSites()[foot]);
  SoleWrench w;
  w.f_W = Eigen::Map<const Eigen::Vector3d>(qfrc.data() + dof);
  const Eigen::Vector3d m_W_anchor = R_W_root * Eigen::Map<const Eigen::Vector3d>(qfrc.data() + dof + 3);
  w.m_W_sole = m_W_anchor + (p_W_anchor - p_W_sole).cross(w.f_W);
  return w;
}

// Round-off bound for two summations of the same contact forces (a few terms, lever arms ≤ 1 m
// from the pelvis): relative 1e-9 of the wrench's size, N or N·m.
double roundOff(const Eigen::Vector3d& f_W, const Eigen::Vector3d& m_W) {
  constexpr double kRelative = 1e-9, kLever_m = 1.0;
  return kRelative * (1.0 + kLever_m * f_W.norm() + m_W.norm());
}

TEST(ContactWrench, QuietStanceMatchesPredictionAndCarriesTheWeight) {
  experiment::Config config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/static.yaml", {});
  experiment::WalkSession session(config);
  const double weight = session.robot().totalMass() * -session.world().model()->opt.gravity[2];
  // The scale that matters is a centre-of-pressure error of 1 mm, m (1 % of the sole's 0.10 m
  // width; the walks' COM tracking is judged at 1 cm).
  constexpr double kCop_m = 1e-3;
  // A per-foot vertical-load error Δf moves the whole-body CoP by Δf·(width/2)/weight: the force
  // tolerance keeps that under kCop_m, N (≈ 8 N).
  const double tol_f_N = kCop_m * weight / (0.5 * config.gait.step_width);
  // Vertical moment, N·m: below the smallest stance moment the project reports (static walk with
  // m_z held at zero: RMS 0.0058 N·m) and 0.07 % of the static free walk's RMS 1.53 N·m, so a
  // prediction error could not pass for either.
  constexpr double kTolMz_Nm = 1e-3;
  // Measured − predicted per foot, component-wise [f; m]: largest |·| and sum of squares.
  std::array<Eigen::Matrix<double, 6, 1>, 2> max_abs, sum_sq;
  for (int foot = 0; foot < 2; ++foot) max_abs[foot].setZero(), sum_sq[foot].setZero();
  int checked = 0;
  while (session.tick() == experiment::SessionStatus::Running && session.record().time < 1.0) {
    const experiment::TickRecord& r = session.record();
    if (r.time < 0.2) continue;  // let the contacts settle
    double f_meas = 0.0;
    for (int foot = 0; foot < 2; ++foot) {
      const sim::FootWrench& m = r.wrench_meas[foot];
      const Eigen::Matrix<double, 6, 1>& p = r.wrench_pred[foot];
      f_meas += m.f_W.z();
      const Eigen::Vector3d df = m.f_W - p.head<3>(), dm = m.m_W_sole - p.tail<3>();
      EXPECT_LT(df.norm(), tol_f_N) << r.time;
      // Horizontal moment about the sole centre = CoP offset × load: 1 mm at this foot's load.
      EXPECT_LT(dm.head<2>().norm(), kCop_m * m.f_W.z()) << r.time;
      EXPECT_NEAR(m.m_W_sole.z(), p[5], kTolMz_Nm) << r.time;
      EXPECT_GE(m.contacts, 3);
      Eigen::Matrix<double, 6, 1> e;
      e << df, dm;
      max_abs[foot] = max_abs[foot].cwiseMax(e.cwiseAbs());
      sum_sq[foot] += e.cwiseProduct(e);
    }
    EXPECT_NEAR(f_meas, weight, 0.005 * weight) << r.time;
    ++checked;
  }
  EXPECT_GT(checked, 500);
  for (int foot = 0; foot < 2; ++foot) {
    const Eigen::Matrix<double, 6, 1> rms = (sum_sq[foot] / std::max(checked, 1)).cwiseSqrt();
    std::printf("quiet stance, %s foot, measured - predicted [f_x f_y f_z (N); m_x m_y m_z (N m)]:\n"
                "  max %.2e %.2e %.2e; %.2e %.2e %.2e\n  RMS %.2e %.2e %.2e; %.2e %.2e %.2e\n",
                foot == 0 ? "left" : "right", max_abs[foot][0], max_abs[foot][1], max_abs[foot][2], max_abs[foot][3],
                max_abs[foot][4], max_abs[foot][5], rms[0], rms[1], rms[2], rms[3], rms[4], rms[5]);
  }
}

// World::measureFeet sums each foot's contacts with its own frames, signs and lever arms; MuJoCo's
// constraint Jacobian does the same sum independently. Every tick of a dynamic walk (double and
// single support, touchdowns, lift-offs), per foot.
TEST(ContactWrench, FootWrenchIsItsContactsGeneralizedForceOnTheFreeJoint) {
  experiment::Config config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml", {});
  experiment::WalkSession session(config);
  // Foot-ticks with any contact, and those with a vertical load above 50 N.
  int touching = 0, loaded = 0;
  while (session.tick() == experiment::SessionStatus::Running && session.record().time < 4.0) {
    const experiment::TickRecord& r = session.record();
    for (int foot = 0; foot < 2; ++foot) {
      const sim::FootWrench& w = r.wrench_meas[foot];
      const SoleWrench ref = constraintWrenchOnFoot(session.world(), foot);
      const double tol = roundOff(ref.f_W, ref.m_W_sole);
      EXPECT_LT((w.f_W - ref.f_W).norm(), tol) << r.time << " foot " << foot;
      EXPECT_LT((w.m_W_sole - ref.m_W_sole).norm(), tol) << r.time << " foot " << foot;
      touching += w.contacts > 0;
      loaded += w.f_W.z() > 50.0;
    }
  }
  EXPECT_EQ(session.status(), experiment::SessionStatus::Running);
  // 2 s of standing on two feet, then steps: loaded feet, and feet touching with little load
  // (touchdowns, lift-offs) among them.
  EXPECT_GT(loaded, 4000);
  EXPECT_GT(touching, loaded);
}

// The centre of pressure is the point of the sole plane about which the ground's wrench has no
// horizontal moment, and the free moment is the vertical moment about it. Checked on the
// independent wrench of constraintWrenchOnFoot; the CoP must also lie on the sole, since every
// contact point is a corner of the foot box.
TEST(ContactWrench, FreeMomentIsTheMomentAboutTheCentreOfPressure) {
  experiment::Config config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml", {});
  experiment::WalkSession session(config);
  const mjModel* m = session.world().model();
  const mjData* d = session.world().data();
  // Vertical load below which a foot's CoP is not checked, N (7 % of the weight: a foot that only
  // touches has a CoP ill-conditioned by its small normal force).
  constexpr double kMinLoad_N = 50.0;
  // How far the CoP may lie outside the sole rectangle, m: contacts sit at the box corners, and a
  // horizontal force f_h ≤ μ f_z (μ = 1) applied half a penetration depth (≤ 0.12 mm in this walk)
  // above the sole plane moves the CoP by at most μ·depth/2, below this.
  constexpr double kCopOutside_m = 1e-4;
  int checked = 0;
  while (session.tick() == experiment::SessionStatus::Running && session.record().time < 4.0) {
    const experiment::TickRecord& r = session.record();
    for (int foot = 0; foot < 2; ++foot) {
      const sim::FootWrench& w = r.wrench_meas[foot];
      if (w.f_W.z() < kMinLoad_N) continue;
      const SoleWrench ref = constraintWrenchOnFoot(session.world(), foot);
      // The independent wrench moved from the sole centre to the measured CoP.
      const Eigen::Vector3d m_W_cop = ref.m_W_sole + (r.p_W_sole[foot] - w.p_W_cop).cross(ref.f_W);
      const double tol = roundOff(ref.f_W, ref.m_W_sole);
      EXPECT_NEAR(m_W_cop.x(), 0.0, tol) << r.time << " foot " << foot;
      EXPECT_NEAR(m_W_cop.y(), 0.0, tol) << r.time << " foot " << foot;
      EXPECT_NEAR(m_W_cop.z(), w.m_z_free, tol) << r.time << " foot " << foot;
      // On the sole plane, inside the foot box's bottom face.
      EXPECT_NEAR(w.p_W_cop.z(), r.p_W_sole[foot].z(), 1e-12) << r.time;
      const int g = session.world().footGeoms()[foot];
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_W_geom(d->geom_xmat + 9 * g);
      const Eigen::Vector3d p_geom_cop =
          R_W_geom.transpose() * (w.p_W_cop - Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g));
      EXPECT_LE(std::abs(p_geom_cop.x()), m->geom_size[3 * g] + kCopOutside_m) << r.time << " foot " << foot;
      EXPECT_LE(std::abs(p_geom_cop.y()), m->geom_size[3 * g + 1] + kCopOutside_m) << r.time << " foot " << foot;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

// Single support of the free dynamic walk, steady state (steps 3 … N−2): the stance foot's
// measured vertical moment (after the physics step) is the controller's prediction for the
// torque it applied (eq. 3, before the step), to 2 % RMS of the moment itself; and it is that
// tick's prediction, not a neighbour's.
TEST(ContactWrench, FreeDynamicWalkStanceMomentIsThePredictedOne) {
  // 8 steps leave 4 steady-state single supports.
  experiment::Config config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml",
                                                     {"gait.steps=8", "control.foot_moment=free"});
  experiment::WalkSession session(config);
  const int steps = config.gait.steps;
  // RMS of the difference as a fraction of the RMS measured moment (the review's bound).
  constexpr double kRelativeRms = 0.02;
  // One steady-state single-support tick: its step, stance m_z measured and predicted, N·m.
  struct Sample {
    int step;
    double mz_meas_Nm, mz_pred_Nm;
  };
  std::vector<Sample> samples;
  while (session.tick() == experiment::SessionStatus::Running) {
    const experiment::TickRecord& r = session.record();
    if (r.contacts.stanceFoot() == -1 || r.step_index < 3 || r.step_index > steps - 2) continue;
    const int stance = r.contacts.stanceFoot() == 0 ? 0 : 1;
    samples.push_back({r.step_index, r.wrench_meas[stance].m_W_sole.z(), r.wrench_pred[stance][5]});
    // The controller's own single-support m_z is the same number as its wrench's.
    EXPECT_DOUBLE_EQ(r.control->m_z_pred, samples.back().mz_pred_Nm) << r.time;
  }
  ASSERT_EQ(session.status(), experiment::SessionStatus::Finished) << session.reason();

  // Sums over a set of ticks: squares of the measured m_z and of a difference (N²·m²), largest
  // |difference| (N·m), ticks.
  struct Sums {
    double meas_sq = 0.0, diff_sq = 0.0, diff_max = 0.0;
    int ticks = 0;
    void add(double meas_Nm, double diff_Nm) {
      meas_sq += meas_Nm * meas_Nm;
      diff_sq += diff_Nm * diff_Nm;
      diff_max = std::max(diff_max, std::abs(diff_Nm));
      ++ticks;
    }
    double rmsMeas() const { return std::sqrt(meas_sq / ticks); }
    double rmsDiff() const { return std::sqrt(diff_sq / ticks); }
  };
  // Measured − predicted per step and over all; and measured against the previous tick's
  // prediction (a measurement one tick late) or the next tick's (one tick early), within a step.
  std::map<int, Sums> per_step;
  Sums all, late, early;
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    per_step[s.step].add(s.mz_meas_Nm, s.mz_meas_Nm - s.mz_pred_Nm);
    all.add(s.mz_meas_Nm, s.mz_meas_Nm - s.mz_pred_Nm);
    if (i > 0 && samples[i - 1].step == s.step) {
      late.add(s.mz_meas_Nm, s.mz_meas_Nm - samples[i - 1].mz_pred_Nm);
      early.add(samples[i - 1].mz_meas_Nm, samples[i - 1].mz_meas_Nm - s.mz_pred_Nm);
    }
  }
  // Every steady-state step has its whole single support (0.45 s at 1 ms, to a tick).
  const int single_ticks = static_cast<int>(
      std::lround(config.gait.half_period * (1.0 - config.gait.double_support_ratio) / config.sim.timestep));
  ASSERT_EQ(static_cast<int>(per_step.size()), steps - 4);
  for (const auto& [step, s] : per_step) {
    EXPECT_NEAR(s.ticks, single_ticks, 1) << "step " << step;
    std::printf("step %d: %d ticks, RMS m_z %.3f N m, RMS measured - predicted %.4f N m (%.2f %%), max %.4f N m\n", step,
                s.ticks, s.rmsMeas(), s.rmsDiff(), 100.0 * s.rmsDiff() / s.rmsMeas(), s.diff_max);
    EXPECT_LE(s.rmsDiff(), kRelativeRms * s.rmsMeas()) << "step " << step;
  }
  std::printf("steady state: RMS m_z %.3f N m, RMS measured - predicted %.4f N m (%.2f %%), max %.4f N m;\n"
              "  against the previous tick's prediction %.4f N m, the next tick's %.4f N m\n",
              all.rmsMeas(), all.rmsDiff(), 100.0 * all.rmsDiff() / all.rmsMeas(), all.diff_max, late.rmsDiff(),
              early.rmsDiff());
  EXPECT_LE(all.rmsDiff(), kRelativeRms * all.rmsMeas());
  // m_z changes by ~0.17 N·m RMS per tick, under the 2 % bound (0.24 N·m): a one-tick lag would
  // pass that bound but for the phase's first tick. The same-tick pairing must be clearly the best.
  EXPECT_LT(all.rmsDiff(), 0.5 * std::min(late.rmsDiff(), early.rmsDiff()));
  // The free walk does load the stance foot with a moment (README: RMS 11.8 N·m), so the
  // comparison is not between two near-zero signals.
  EXPECT_GT(all.rmsMeas(), 5.0);
}

}  // namespace
}  // namespace armswing

namespace armswing {
namespace {

// Standing feet over a floor patch touch the patch only, with the patch's friction; off it, the
// floor (its box before the patch) with the floor's. Feet across the patch's edge touch both.
TEST(FloorPatch, FeetOverThePatchTouchOnlyThePatch) {
  for (const bool over : {true, false}) {
    SCOPED_TRACE(over ? "over the patch" : "before the patch");
    experiment::Config config = experiment::loadConfig(
        std::string(ARMSWING_SOURCE_DIR) + "/configs/static.yaml",
        {"ground.friction=0.9", "ground.patch_friction=0.3", over ? "ground.patch_start=-0.5" : "ground.patch_start=2",
         "ground.patch_length=1"});
    experiment::WalkSession session(config);
    EXPECT_DOUBLE_EQ(session.world().feetFriction(), 0.3);  // the lower of the floor's and the patch's
    for (int i = 0; i < 200; ++i) session.tick();
    const mjModel* m = session.world().model();
    const mjData* d = session.world().data();
    const int patch = mj_name2id(m, mjOBJ_GEOM, model::names::kFloorPatchGeom);
    ASSERT_GE(d->ncon, 6);
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      const bool with_patch = c.geom1 == patch || c.geom2 == patch;
      EXPECT_EQ(with_patch, over) << i;
      EXPECT_DOUBLE_EQ(c.friction[0], over ? 0.3 : 0.9);
    }
  }
  // Soles centred 6 cm ahead of the ankles at x ≈ 0: a patch from x = 0 leaves heels on the floor.
  experiment::WalkSession across(experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/static.yaml",
                                                        {"ground.patch_friction=0.3", "ground.patch_start=0.0"}));
  for (int i = 0; i < 200; ++i) across.tick();
  const mjModel* m = across.world().model();
  const mjData* d = across.world().data();
  const int patch = mj_name2id(m, mjOBJ_GEOM, model::names::kFloorPatchGeom);
  int on_patch = 0, off_patch = 0;
  for (int i = 0; i < d->ncon; ++i) (d->contact[i].geom1 == patch || d->contact[i].geom2 == patch ? on_patch : off_patch)++;
  EXPECT_GT(on_patch, 0);
  EXPECT_GT(off_patch, 0);
  EXPECT_EQ(across.status(), experiment::SessionStatus::Running);
}

}  // namespace
}  // namespace armswing
