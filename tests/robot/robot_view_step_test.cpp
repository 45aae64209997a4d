// RobotView::updateFromStep (the view taking mj_step1's kinematics, COM, qM, its factor and bias
// from the simulation's data) answers every query exactly as RobotView::update on the same state.
#include <gtest/gtest.h>

#include "../support/human_fixture.hpp"
#include "robot/robot_view.hpp"

namespace armswing {
namespace {

TEST(RobotViewStep, UpdateFromStepEqualsUpdateExactly) {
  test::HumanFixture f(5);
  const mjModel* m = f.model.get();
  const sim::DataPtr sim_data{mj_copyData(nullptr, m, f.data.get())};
  mjData* d = sim_data.get();
  mj_step1(m, d);
  robot::RobotView computed(m), taken(m);
  computed.update(d->qpos, d->qvel);
  // A different state first, so that nothing is left over from the view's own data.
  taken.update(m->qpos0, f.data->qvel);
  taken.updateFromStep(d);
  EXPECT_EQ(computed.A(), taken.A());
  EXPECT_EQ(computed.bias(), taken.bias());
  EXPECT_EQ(computed.qvel(), taken.qvel());
  EXPECT_EQ(computed.p_W_com(), taken.p_W_com());
  EXPECT_EQ(computed.comBiasAcceleration(), taken.comBiasAcceleration());
  const int n = m->nv;
  Eigen::MatrixXd J1(6, n), J2(6, n), C1(3, n), C2(3, n);
  computed.comJacobian(C1);
  taken.comJacobian(C2);
  EXPECT_EQ(C1, C2);
  for (int s = 0; s < m->nsite; ++s) {
    computed.siteJacobian(s, J1);
    taken.siteJacobian(s, J2);
    EXPECT_EQ(J1, J2) << "site " << s;
    EXPECT_EQ(computed.siteBiasAcceleration(s), taken.siteBiasAcceleration(s)) << "site " << s;
    EXPECT_EQ(computed.p_W_site(s), taken.p_W_site(s));
    EXPECT_EQ(computed.R_W_site(s), taken.R_W_site(s));
  }
  for (int b = 1; b < m->nbody; ++b) {
    computed.bodyLinearJacobian(b, C1);
    taken.bodyLinearJacobian(b, C2);
    EXPECT_EQ(C1, C2) << "body " << b;
    EXPECT_EQ(computed.bodyBiasAcceleration(b), taken.bodyBiasAcceleration(b)) << "body " << b;
    EXPECT_EQ(computed.R_W_body(b), taken.R_W_body(b));
  }
  // The factor: the same solve, bit for bit.
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(n, 3), X1(n, 3), X2(n, 3);
  computed.solveA(X1, Y);
  taken.solveA(X2, Y);
  EXPECT_EQ(X1, X2);
  computed.solveAHalf(X1, Y);
  taken.solveAHalf(X2, Y);
  EXPECT_EQ(X1, X2);
  // The body velocities (the tick's measures read them).
  for (int i = 0; i < 6 * m->nbody; ++i) ASSERT_EQ(computed.data()->cvel[i], taken.data()->cvel[i]);
}

}  // namespace
}  // namespace armswing
