#include "wbc/small_dense.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace armswing::wbc {

namespace {

// Σ a_i b_i over i < n, in two interleaved partial sums (even and odd i) added at the end.
inline double dot(const double* __restrict a, const double* __restrict b, int n) {
  double s0 = 0.0, s1 = 0.0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
  }
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

// y_i −= s x_i over i < n.
inline void subScaled(double* __restrict y, double s, const double* __restrict x, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) y[i] -= s * x[i];
}

// y_i −= (s0 x0_i + s1 x1_i) + (s2 x2_i + s3 x3_i) over i < n: four columns in one pass over y.
inline void subScaled4(double* __restrict y, const double* s, const double* __restrict x0,
                       const double* __restrict x1, const double* __restrict x2, const double* __restrict x3,
                       Eigen::Index n) {
  const double s0 = s[0], s1 = s[1], s2 = s[2], s3 = s[3];
  for (Eigen::Index i = 0; i < n; ++i) y[i] -= (s0 * x0[i] + s1 * x1[i]) + (s2 * x2[i] + s3 * x3[i]);
}

// a21 −= A20 t over the k columns of A20 (rs rows from `a20`, column stride `ld`): a gemv, four
// columns per pass over a21.
inline void subGemv(double* __restrict a21, const double* a20, Eigen::Index ld, const double* t, int k,
                    Eigen::Index rs) {
  int j = 0;
  for (; j + 3 < k; j += 4) {
    const double* c = a20 + j * ld;
    subScaled4(a21, t + j, c, c + ld, c + 2 * ld, c + 3 * ld, rs);
  }
  for (; j < k; ++j) subScaled(a21, t[j], a20 + j * ld, rs);
}

}  // namespace

bool SmallCholesky::compute(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  // Left-looking, column by column (Eigen's unblocked LLT): with row k of L known up to column k,
  // L(k, k) = √(A(k, k) − |L(k, :k)|²) and L(k+1:, k) = (A(k+1:, k) − L(k+1:, :k) L(k, :k)ᵀ) / L(k, k).
  const int n = size();
  L_ = A;
  double* L = L_.data();
  double lo = 0.0, hi = 0.0;  // smallest and largest L_ii
  ok_ = false;
  for (int k = 0; k < n; ++k) {
    double pivot = L[k * n + k];
    for (int j = 0; j < k; ++j) {
      temp_[j] = L[j * n + k];
      pivot -= temp_[j] * temp_[j];
    }
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double d = std::sqrt(pivot);
    L[k * n + k] = d;
    const int rs = n - k - 1;
    double* a21 = L + k * n + k + 1;
    subGemv(a21, L + k + 1, n, temp_.data(), k, rs);
    const double inv_d = 1.0 / d;
    for (int i = 0; i < rs; ++i) a21[i] *= inv_d;
    lo = k == 0 ? d : std::min(lo, d);
    hi = k == 0 ? d : std::max(hi, d);
  }
  ratio_ = n == 0 ? 1.0 : (lo / hi) * (lo / hi);
  ok_ = std::isfinite(ratio_);
  return ok_;
}

void SmallCholesky::solveL(Eigen::Ref<Eigen::MatrixXd> X) const {
  const int n = size();
  const double* L = L_.data();
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    double* x = X.col(c).data();
    for (int j = 0; j < n; ++j) {
      const double* Lj = L + static_cast<Eigen::Index>(j) * n;
      x[j] /= Lj[j];
      subScaled(x + j + 1, x[j], Lj + j + 1, n - j - 1);
    }
  }
}

void SmallCholesky::solveLT(Eigen::Ref<Eigen::MatrixXd> X) const {
  const int n = size();
  const double* L = L_.data();
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    double* x = X.col(c).data();
    for (int j = n - 1; j >= 0; --j) {
      const double* Lj = L + static_cast<Eigen::Index>(j) * n;
      x[j] = (x[j] - dot(Lj + j + 1, x + j + 1, n - j - 1)) / Lj[j];
    }
  }
}

void SmallCholesky::solveLTRight(Eigen::Ref<Eigen::MatrixXd> X) const {
  // Y = X L⁻ᵀ ⇔ Y Lᵀ = X: column j of Y is (X_j − Σ_{i<j} L(j, i) Y_i) / L(j, j).
  const int n = size();
  const Eigen::Index rows = X.rows();
  const double* L = L_.data();
  for (int j = 0; j < n; ++j) {
    double* yj = X.col(j).data();
    int i = 0;
    for (; i + 3 < j; i += 4) {
      const double s[4] = {L[i * n + j], L[(i + 1) * n + j], L[(i + 2) * n + j], L[(i + 3) * n + j]};
      subScaled4(yj, s, X.col(i).data(), X.col(i + 1).data(), X.col(i + 2).data(), X.col(i + 3).data(), rows);
    }
    for (; i < j; ++i) subScaled(yj, L[i * n + j], X.col(i).data(), rows);
    const double inv = 1.0 / L[j * n + j];
    for (Eigen::Index r = 0; r < rows; ++r) yj[r] *= inv;
  }
}

bool SmallPivotedLdlt::compute(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  const int n = size();
  LD_ = A;
  Eigen::MatrixXd& M = LD_;
  ok_ = true;
  bool found_zero_pivot = false;
  for (int k = 0; k < n; ++k) {
    // The largest |diagonal| of the corner (first of equals), swapped to k in the lower triangle.
    int big = k;
    for (int j = k + 1; j < n; ++j) {
      if (std::abs(M(j, j)) > std::abs(M(big, big))) big = j;
    }
    transpositions_[k] = big;
    if (big != k) {
      for (int j = 0; j < k; ++j) std::swap(M(k, j), M(big, j));
      for (int i = big + 1; i < n; ++i) std::swap(M(i, k), M(i, big));
      std::swap(M(k, k), M(big, big));
      for (int i = k + 1; i < big; ++i) std::swap(M(i, k), M(big, i));
    }
    // Left-looking: row k of L D against the columns before k.
    const int rs = n - k - 1;
    if (k > 0) {
      double akk = M(k, k);
      for (int j = 0; j < k; ++j) {
        temp_[j] = M(j, j) * M(k, j);
        akk -= M(k, j) * temp_[j];
      }
      M(k, k) = akk;
      if (rs > 0) subGemv(&M(k + 1, k), &M(k + 1, 0), n, temp_.data(), k, rs);
    }
    const double pivot = M(k, k);
    const bool valid = std::abs(pivot) > 0.0;
    if (k == 0 && !valid) {
      for (int j = 0; j < n; ++j) transpositions_[j] = j;
      ok_ = false;
      break;
    }
    if (rs > 0 && valid) {
      for (int i = k + 1; i < n; ++i) M(i, k) /= pivot;
    } else if (rs > 0) {
      for (int i = k + 1; i < n; ++i) ok_ = ok_ && M(i, k) == 0.0;
    }
    if (found_zero_pivot && valid) ok_ = false;
    else if (!valid) found_zero_pivot = true;
  }
  d_ = LD_.diagonal();
  return ok_;
}

double SmallPivotedLdlt::pivotRatio() const {
  if (!ok_ || !d_.allFinite() || d_.size() == 0) return 0.0;
  const double ratio = std::max(d_.minCoeff(), 0.0) / d_.maxCoeff();
  return std::isfinite(ratio) ? ratio : 0.0;
}

void SmallPivotedLdlt::solveInPlace(Eigen::Ref<Eigen::VectorXd> x) const {
  const int n = size();
  const Eigen::MatrixXd& M = LD_;
  for (int i = 0; i < n; ++i) std::swap(x[i], x[transpositions_[i]]);
  for (int j = 0; j < n; ++j) subScaled(&x[j + 1], x[j], &M(j + 1, j), n - j - 1);  // L⁻¹
  const double tiny = std::numeric_limits<double>::min();
  for (int i = 0; i < n; ++i) x[i] = std::abs(d_[i]) > tiny ? x[i] / d_[i] : 0.0;
  for (int j = n - 1; j >= 0; --j) x[j] -= dot(&M(j + 1, j), &x[j + 1], n - j - 1);  // L⁻ᵀ
  for (int i = n - 1; i >= 0; --i) std::swap(x[i], x[transpositions_[i]]);
}

void addProduct(Eigen::Ref<Eigen::MatrixXd> Y, const Eigen::Ref<const Eigen::MatrixXd>& X,
                const Eigen::Ref<const Eigen::MatrixXd>& S, bool transpose_S, double alpha) {
  const Eigen::Index rows = X.rows(), p = X.cols(), q_end = transpose_S ? S.rows() : S.cols();
  // −α S(i, q) (or −α S(q, i)): the factors subScaled takes.
  const auto factor = [&](Eigen::Index i, Eigen::Index q) { return -alpha * (transpose_S ? S(q, i) : S(i, q)); };
  for (Eigen::Index q = 0; q < q_end; ++q) {
    double* y = Y.col(q).data();
    Eigen::Index i = 0;
    for (; i + 3 < p; i += 4) {
      const double s[4] = {factor(i, q), factor(i + 1, q), factor(i + 2, q), factor(i + 3, q)};
      subScaled4(y, s, X.col(i).data(), X.col(i + 1).data(), X.col(i + 2).data(), X.col(i + 3).data(), rows);
    }
    for (; i < p; ++i) subScaled(y, factor(i, q), X.col(i).data(), rows);
  }
}

}  // namespace armswing::wbc
