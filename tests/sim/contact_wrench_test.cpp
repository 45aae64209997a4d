// Identity 7 of controller-math.md §5 and the measurement of §6: in quiet stance the simulator's
// contact wrenches carry the body's weight and agree with the controller's prediction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "experiment/config.hpp"
#include "experiment/walk_session.hpp"

namespace armswing {
namespace {

TEST(ContactWrench, QuietStanceMatchesPredictionAndCarriesTheWeight) {
  experiment::Config config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/static.yaml", {});
  experiment::WalkSession session(config);
  const double weight = session.robot().totalMass() * 9.81;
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

TEST(ContactWrench, FreeMomentIsTheMomentAboutTheCentreOfPressure) {
  experiment::Config config = experiment::loadConfig(std::string(ARMSWING_SOURCE_DIR) + "/configs/dynamic.yaml", {});
  experiment::WalkSession session(config);
  int checked = 0;
  while (session.tick() == experiment::SessionStatus::Running && session.record().time < 4.0) {
    const experiment::TickRecord& r = session.record();
    for (int foot = 0; foot < 2; ++foot) {
      const sim::FootWrench& w = r.wrench_meas[foot];
      if (w.f_W.z() < 50.0) continue;
      // Moments about the CoP have no horizontal part; transporting back gives M(o).
      const Eigen::Vector3d o = r.p_W_sole[foot];
      const Eigen::Vector3d m_cop = w.m_W_sole - (w.p_W_cop - o).cross(w.f_W);
      EXPECT_NEAR(m_cop.x(), 0.0, 1e-6 * (1 + w.m_W_sole.norm()));
      EXPECT_NEAR(m_cop.y(), 0.0, 1e-6 * (1 + w.m_W_sole.norm()));
      EXPECT_NEAR(m_cop.z(), w.m_z_free, 1e-9 * (1 + w.m_W_sole.norm()));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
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
