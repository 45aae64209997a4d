// ZMP preview control of the cart-table model (Kajita et al. 2003, with the integral-action
// preview servo of Katayama et al. 1985). One horizontal axis; pure Eigen.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace armswing::gait {

// Preview-control gains for one COM height and control period, and the controller itself.
// Model per axis: state [x, xd, xdd] (m, m/s, m/s^2), input jerk (m/s^3), output
// ZMP p = x - (com_height / g) xdd (m).
class ZmpPreview {
 public:
  // Computes the gains: solves the discrete Riccati equation by iteration (throws
  // std::runtime_error if it does not converge) and the preview gains over preview_samples.
  // `gravity_mps2`: |g| of the model, m/s².
  ZmpPreview(double com_height_m, double gravity_mps2, double dt_s, int preview_samples, double q_e = 1.0,
             double r = 1e-6);

  // Runs the controller from rest at x0_m over n_samples periods tracking zmp_ref_m (sample k
  // at k*dt; indices beyond its end use its last value). Returns the state at k*dt, k < n_samples.
  std::vector<Eigen::Vector3d> run(double x0_m, const std::vector<double>& zmp_ref_m,
                                   int n_samples) const;

  // Integral gain on the summed ZMP error.
  double integralGain() const noexcept { return g_i_; }

  // State-feedback gain on [x, xd, xdd].
  const Eigen::RowVector3d& stateGain() const noexcept { return g_x_; }

  // Preview gains on the future reference, j = 1..preview_samples (stored from index 0).
  const std::vector<double>& previewGains() const noexcept { return g_d_; }
  // The preview sum Σ_j Gd(j) ref(k+j) for every k < n_samples (m/s³), from `ref` (m, sample k at
  // index k, at least n_samples + preview_samples long). Gd(j) = Btᵀ(Acᵀ)^(j−2)X(1)/s for j ≥ 2, so
  // the sum is a backward recursion on a 4-vector: O(n) rather than O(n · preview_samples).
  std::vector<double> previewSums(const std::vector<double>& ref, int n_samples) const;

  // Discrete state transition and input matrix for one period.
  const Eigen::Matrix3d& A() const noexcept { return a_; }
  const Eigen::Vector3d& B() const noexcept { return b_; }

  // Output row: ZMP = C * state.
  const Eigen::RowVector3d& C() const noexcept { return c_; }

  // Riccati iterations it took to converge.
  int riccatiIterations() const noexcept { return riccati_iterations_; }

 private:
  // Cart-table model: state transition, jerk input and ZMP output row.
  Eigen::Matrix3d a_;
  Eigen::Vector3d b_;
  Eigen::RowVector3d c_;
  // Integral gain, state gain and preview gains (Gd(1..N) at 0..N-1).
  double g_i_ = 0.0;
  Eigen::RowVector3d g_x_;
  std::vector<double> g_d_;
  // The recursion's terms: Acᵀ (closed-loop transition, transposed), X(1) and X(N) = (Acᵀ)^(N−1) X(1)
  // of the preview gains, and Btᵀ/s, which maps a sum of them to the jerk's preview term.
  Eigen::Matrix4d a_c_t_;
  Eigen::Vector4d x_first_, x_last_;
  Eigen::RowVector4d b_t_over_s_;
  // Riccati iterations it took to converge.
  int riccati_iterations_ = 0;
};

}  // namespace armswing::gait
