#include "experiment/com_reentry.hpp"

namespace armswing::experiment {

ComReentry::ComReentry(int nv) : J_com_(3, nv) {}

void ComReentry::apply(double t, const robot::RobotView& robot, const wbc::TaskSpec& com_x, int com_x_index,
                       wbc::TaskReference& ref) {
  if (t < t_last_) {
    off_ = false;
    t0_ = -std::numeric_limits<double>::infinity();
  }
  t_last_ = t;
  wbc::TaskTarget& target = ref.targets[static_cast<std::size_t>(com_x_index)];
  if (!wbc::taskActive(com_x, ref.contacts)) {
    off_ = true;
    return;
  }
  if (off_) {
    off_ = false;
    robot.comJacobian(J_com_);
    t0_ = t;
    e0_ = robot.p_W_com().x() - target.x[0];
    v0_ = J_com_.row(0).dot(robot.qvel()) - target.v[0];
  }
  const double tau = (t - t0_) / kBlend_s;
  if (!(tau >= 0.0 && tau < 1.0)) return;
  // Quintic from (e0, v0, 0) to (0, 0, 0): e = e0 h0(τ) + v0 T h1(τ).
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau, T = kBlend_s;
  const double h0 = 1 - 10 * t3 + 15 * t4 - 6 * t5, h0d = -30 * t2 + 60 * t3 - 30 * t4,
               h0dd = -60 * tau + 180 * t2 - 120 * t3;
  const double h1 = tau - 6 * t3 + 8 * t4 - 3 * t5, h1d = 1 - 18 * t2 + 32 * t3 - 15 * t4,
               h1dd = -36 * tau + 96 * t2 - 60 * t3;
  target.x[0] += e0_ * h0 + v0_ * T * h1;
  target.v[0] += (e0_ * h0d + v0_ * T * h1d) / T;
  target.a[0] += (e0_ * h0dd + v0_ * T * h1dd) / (T * T);
}

}  // namespace armswing::experiment
