// Identities 1-2 of controller-math.md §5 on the full human model.
#include "robot/robot_view.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "../support/human_fixture.hpp"
#include "model/human_model.hpp"

namespace armswing {
namespace {

using test::HumanFixture;

// Pose of a site after integrating q by q̇·h from the fixture state.
struct SitePose {
  Eigen::Vector3d p;
  Eigen::Matrix3d R;
};

SitePose sitePoseAt(const mjModel* m, const mjData* d0, int site, double h) {
  mjData* d = mj_makeData(m);
  mju_copy(d->qpos, d0->qpos, m->nq);
  mj_integratePos(m, d->qpos, d0->qvel, h);
  mj_kinematics(m, d);
  SitePose out{Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site),
               Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site)};
  mj_deleteData(d);
  return out;
}

// A robot view at the state q ⊕ q̇h with the same velocity q̇.
std::unique_ptr<robot::RobotView> viewShiftedAlongVelocity(const mjModel* m, const mjData* d0, double h) {
  auto view = std::make_unique<robot::RobotView>(m);
  std::vector<double> q(d0->qpos, d0->qpos + m->nq);
  mj_integratePos(m, q.data(), d0->qvel, h);
  view->update(q.data(), d0->qvel);
  return view;
}

// J q̇ of a site at the state q ⊕ q̇h (velocity unchanged).
Eigen::Matrix<double, 6, 1> siteVelocityAt(const mjModel* m, const mjData* d0, int site, double h) {
  const auto view = viewShiftedAlongVelocity(m, d0, h);
  Eigen::MatrixXd J(6, m->nv);
  view->siteJacobian(site, J);
  return J * view->qvel();
}

TEST(RobotView, InertiaEqualsInverseDynamicsColumns) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const sim::DataPtr state{mj_copyData(nullptr, m, f.data.get())};
  mjData* d = state.get();
  mj_forward(m, d);
  std::vector<double> qacc(m->nv, 0.0), tau0(m->nv), tau(m->nv);
  mju_copy(d->qacc, qacc.data(), m->nv);
  mj_rne(m, d, 1, tau0.data());
  EXPECT_NEAR((Eigen::Map<Eigen::VectorXd>(tau0.data(), m->nv) - view.bias()).norm(), 0.0, 1e-9);
  for (int j = 0; j < m->nv; ++j) {
    mju_zero(d->qacc, m->nv);
    d->qacc[j] = 1.0;
    mj_rne(m, d, 1, tau.data());
    for (int i = 0; i < m->nv; ++i) EXPECT_NEAR(tau[i] - tau0[i], view.A()(i, j), 1e-9) << i << "," << j;
  }
  EXPECT_TRUE(view.A().isApprox(view.A().transpose(), 1e-12));
}

TEST(RobotView, SiteJacobianMatchesFiniteDifferences) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const int site = mj_name2id(m, mjOBJ_SITE, model::names::kSoleSiteR);
  Eigen::MatrixXd J(6, m->nv);
  view.siteJacobian(site, J);
  const double h = 1e-6;
  const SitePose a = sitePoseAt(m, f.data.get(), site, -h), b = sitePoseAt(m, f.data.get(), site, h);
  const Eigen::Vector3d v_fd = (b.p - a.p) / (2 * h);
  const Eigen::AngleAxisd dR(Eigen::Matrix3d(b.R * a.R.transpose()));
  const Eigen::Vector3d w_fd = dR.angle() * dR.axis() / (2 * h);
  const Eigen::Matrix<double, 6, 1> v = J * view.qvel();
  EXPECT_LT((v.head<3>() - v_fd).norm(), 1e-6 * (1 + v_fd.norm()));
  EXPECT_LT((v.tail<3>() - w_fd).norm(), 1e-6 * (1 + w_fd.norm()));
}

TEST(RobotView, SiteBiasAccelerationMatchesFiniteDifferenceOfJqdot) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  for (const char* name : {model::names::kSoleSiteL, model::names::kSoleSiteR}) {
    const int site = mj_name2id(m, mjOBJ_SITE, name);
    const double h = 1e-6;
    const Eigen::Matrix<double, 6, 1> fd =
        (siteVelocityAt(m, f.data.get(), site, h) - siteVelocityAt(m, f.data.get(), site, -h)) / (2 * h);
    const Eigen::Matrix<double, 6, 1> jdqd = view.siteBiasAcceleration(site);
    EXPECT_LT((jdqd - fd).norm(), 1e-5 * (1 + fd.norm())) << name << "\n" << jdqd.transpose() << "\n" << fd.transpose();
  }
}

TEST(RobotView, ComJacobianAndBiasMatchFiniteDifferences) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  Eigen::MatrixXd J(3, m->nv);
  view.comJacobian(J);
  const Eigen::Vector3d v = J * view.qvel();
  const Eigen::Vector3d jdqd = view.comBiasAcceleration();
  const double h = 1e-6;
  auto comAndVel = [&](double s, Eigen::Vector3d& p, Eigen::Vector3d& vel) {
    const auto w = viewShiftedAlongVelocity(m, f.data.get(), s);
    Eigen::MatrixXd Jw(3, m->nv);
    w->comJacobian(Jw);
    p = w->p_W_com();
    vel = Jw * w->qvel();
  };
  Eigen::Vector3d pa, va, pb, vb;
  comAndVel(-h, pa, va);
  comAndVel(h, pb, vb);
  EXPECT_LT((v - (pb - pa) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((jdqd - (vb - va) / (2 * h)).norm(), 1e-5 * (1 + jdqd.norm()));
}

// The COM Jacobian (from cdof) and J̇q̇ (from cfrc_int) equal MuJoCo's per-body sums.
TEST(RobotView, ComJacobianAndBiasEqualPerBodySums) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const sim::DataPtr state{mj_copyData(nullptr, m, f.data.get())};
  mjData* d = state.get();
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mju_zero(d->qacc, m->nv);
  mj_rnePostConstraint(m, d);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> Jref(3, m->nv);
  mj_jacSubtreeCom(m, d, Jref.data(), 0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    mjtNum acc[6];
    mj_objectAcceleration(m, d, mjOBJ_BODY, b, acc, 0);
    sum += m->body_mass[b] * (Eigen::Map<const Eigen::Vector3d>(acc + 3) + Eigen::Map<const Eigen::Vector3d>(m->opt.gravity));
    mass += m->body_mass[b];
  }
  Eigen::MatrixXd J(3, m->nv);
  view.comJacobian(J);
  EXPECT_LT((J - Jref).norm(), 1e-12 * Jref.norm());
  EXPECT_LT((view.comBiasAcceleration() - sum / mass).norm(), 1e-12 * (1 + sum.norm() / mass));
}

TEST(RobotView, BodyBiasAccelerationMatchesFiniteDifference) {
  HumanFixture f;
  const mjModel* m = f.model.get();
  robot::RobotView view(m);
  view.update(f.data->qpos, f.data->qvel);
  const int body = mj_name2id(m, mjOBJ_BODY, model::names::kTorso);
  const double h = 1e-6;
  auto vel = [&](double s) {
    const auto w = viewShiftedAlongVelocity(m, f.data.get(), s);
    Eigen::MatrixXd Jp(3, m->nv), Jr(3, m->nv);
    w->bodyLinearJacobian(body, Jp);
    w->bodyAngularJacobian(body, Jr);
    Eigen::Matrix<double, 6, 1> out;
    out << Jp * w->qvel(), Jr * w->qvel();
    return out;
  };
  const Eigen::Matrix<double, 6, 1> fd = (vel(h) - vel(-h)) / (2 * h);
  EXPECT_LT((view.bodyBiasAcceleration(body) - fd).norm(), 1e-5 * (1 + fd.norm()));
}

}  // namespace
}  // namespace armswing
