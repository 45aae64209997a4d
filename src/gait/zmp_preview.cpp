// ZMP preview control: Riccati solution, gains and the closed-loop run over a reference.
#include "gait/zmp_preview.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace armswing::gait {

namespace {

// Riccati iteration stops when the largest change is below this fraction of the largest entry.
constexpr double kRiccatiRelTol = 1e-12;
// Riccati iteration cap.
constexpr int kRiccatiMaxIterations = 1000000;

}  // namespace

ZmpPreview::ZmpPreview(double com_height_m, double gravity_mps2, double dt_s, int preview_samples, double q_e,
                       double r) {
  if (!(com_height_m > 0.0) || !(gravity_mps2 > 0.0) || !(dt_s > 0.0) || preview_samples < 0 || !(q_e > 0.0) ||
      !(r > 0.0)) {
    throw std::invalid_argument("ZmpPreview: need com_height > 0, gravity > 0, dt > 0, preview_samples >= 0, "
                                "q_e > 0 and r > 0");
  }
  const double dt = dt_s;
  a_ << 1.0, dt, dt * dt / 2.0, 0.0, 1.0, dt, 0.0, 0.0, 1.0;
  b_ << dt * dt * dt / 6.0, dt * dt / 2.0, dt;
  c_ << 1.0, 0.0, -com_height_m / gravity_mps2;

  // Augmented (error, state increment) system: [e; dx](k+1) = At [e; dx](k) + Bt du(k).
  Eigen::Matrix4d a_t = Eigen::Matrix4d::Zero();
  a_t(0, 0) = 1.0;
  a_t.block<1, 3>(0, 1) = c_ * a_;
  a_t.block<3, 3>(1, 1) = a_;
  Eigen::Vector4d b_t;
  b_t(0) = (c_ * b_)(0);
  b_t.tail<3>() = b_;
  Eigen::Matrix4d q_t = Eigen::Matrix4d::Zero();
  q_t(0, 0) = q_e;

  // Discrete algebraic Riccati equation by fixed-point iteration.
  Eigen::Matrix4d p = q_t;
  bool converged = false;
  for (int i = 1; i <= kRiccatiMaxIterations; ++i) {
    const double s = r + b_t.dot(p * b_t);
    const Eigen::RowVector4d pb_t_a = b_t.transpose() * p * a_t;
    Eigen::Matrix4d p_next = q_t + a_t.transpose() * p * a_t - pb_t_a.transpose() * pb_t_a / s;
    p_next = 0.5 * (p_next + p_next.transpose()).eval();
    const double change = (p_next - p).cwiseAbs().maxCoeff();
    p = p_next;
    if (!std::isfinite(change)) break;
    if (change <= kRiccatiRelTol * p.cwiseAbs().maxCoeff()) {
      riccati_iterations_ = i;
      converged = true;
      break;
    }
  }
  if (!converged) {
    throw std::runtime_error("ZmpPreview: Riccati iteration did not converge within " +
                             std::to_string(kRiccatiMaxIterations) + " iterations");
  }

  // Feedback gains K = [Gi, Gx] and the closed-loop matrix.
  const double s = r + b_t.dot(p * b_t);
  const Eigen::RowVector4d k = b_t.transpose() * p * a_t / s;
  g_i_ = k(0);
  g_x_ = k.tail<3>();
  const Eigen::Matrix4d a_c = a_t - b_t * k;

  // Preview gains: Gd(1) = -Gi, X(1) = -Ac^T P I, Gd(j) = Bt^T X(j-1) / s, X(j) = Ac^T X(j-1).
  g_d_.assign(static_cast<std::size_t>(preview_samples), 0.0);
  a_c_t_ = a_c.transpose();
  b_t_over_s_ = b_t.transpose() / s;
  x_first_ = -a_c_t_ * p * Eigen::Vector4d::UnitX();
  Eigen::Vector4d x = x_first_;
  for (int j = 0; j < preview_samples; ++j) {
    if (j == 0) {
      g_d_[0] = -g_i_;
    } else {
      g_d_[static_cast<std::size_t>(j)] = b_t.dot(x) / s;
      x = (a_c_t_ * x).eval();
    }
  }
  x_last_ = x;
}

std::vector<double> ZmpPreview::previewSums(const std::vector<double>& ref, int n_samples) const {
  // sum(k) = −Gi ref(k+1) + Btᵀ w(k)/s, w(k) = Σ_{j=1}^{N−1} (Acᵀ)^(j−1) X(1) ref(k+1+j), and
  // w(k) = X(1) ref(k+2) + Acᵀ w(k+1) − (Acᵀ)^(N−1) X(1) ref(k+1+N): the last sample's w directly,
  // then backwards (Acᵀ is stable, so rounding decays).
  const int horizon = static_cast<int>(g_d_.size());
  std::vector<double> sums(static_cast<std::size_t>(std::max(n_samples, 0)), 0.0);
  if (n_samples <= 0 || horizon == 0) return sums;
  if (ref.size() < static_cast<std::size_t>(n_samples + horizon)) {
    throw std::invalid_argument("ZmpPreview::previewSums: the reference has " + std::to_string(ref.size()) +
                                " samples; it needs n_samples + preview_samples = " +
                                std::to_string(n_samples + horizon));
  }
  Eigen::Vector4d w = Eigen::Vector4d::Zero();
  if (horizon >= 2) {
    Eigen::Vector4d x = x_first_;
    for (int j = 1; j < horizon; ++j) {
      w += x * ref[static_cast<std::size_t>(n_samples + j)];
      x = (a_c_t_ * x).eval();
    }
  }
  // The nearest nonzero reference sample after k: a window of zeros sums to exactly zero (as the
  // direct sum does; nothing moves before a step enters the preview), and the recursion restarts there.
  int nearest_nonzero = std::numeric_limits<int>::max();
  for (int i = n_samples + horizon - 1; i > n_samples; --i) {
    if (ref[static_cast<std::size_t>(i)] != 0.0) nearest_nonzero = i;
  }
  for (int k = n_samples - 1; k >= 0; --k) {
    if (ref[static_cast<std::size_t>(k + 1)] != 0.0) nearest_nonzero = k + 1;
    if (nearest_nonzero > k + horizon) {
      w.setZero();
      continue;
    }
    if (k < n_samples - 1 && horizon >= 2) {
      w = (x_first_ * ref[static_cast<std::size_t>(k + 2)] + a_c_t_ * w -
           x_last_ * ref[static_cast<std::size_t>(k + 1 + horizon)]).eval();
    }
    sums[static_cast<std::size_t>(k)] = -g_i_ * ref[static_cast<std::size_t>(k + 1)] + b_t_over_s_ * w;
  }
  return sums;
}

std::vector<Eigen::Vector3d> ZmpPreview::run(double x0_m, const std::vector<double>& zmp_ref_m,
                                             int n_samples) const {
  std::vector<Eigen::Vector3d> states;
  if (n_samples <= 0) return states;
  states.reserve(static_cast<std::size_t>(n_samples));
  // Work relative to the start so that "at rest at x0" is the controller's zero state. The
  // reference every sample and its preview reach, once: past its end it holds its last value.
  const std::size_t horizon = g_d_.size();
  std::vector<double> ref(static_cast<std::size_t>(n_samples) + horizon, 0.0);
  if (!zmp_ref_m.empty()) {
    for (std::size_t k = 0; k < ref.size(); ++k) ref[k] = zmp_ref_m[std::min(k, zmp_ref_m.size() - 1)] - x0_m;
  }
  const std::vector<double> preview = previewSums(ref, n_samples);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double error_sum = 0.0;
  for (long k = 0; k < n_samples; ++k) {
    states.push_back(x + Eigen::Vector3d(x0_m, 0.0, 0.0));
    error_sum += (c_ * x)(0) - ref[static_cast<std::size_t>(k)];
    const double jerk = -g_i_ * error_sum - (g_x_ * x)(0) - preview[static_cast<std::size_t>(k)];
    x = (a_ * x + b_ * jerk).eval();
  }
  return states;
}

}  // namespace armswing::gait
