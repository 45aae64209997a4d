#include "experiment/yaw_budget.hpp"

#include <cmath>

namespace armswing::experiment {

YawTerms yawTerms(const std::array<sim::FootWrench, 2>& wrench_W, const Eigen::Vector3d& p_W_com) {
  YawTerms terms;
  for (const sim::FootWrench& w : wrench_W) {
    if (w.contacts == 0) continue;
    const Eigen::Vector3d d_W = w.p_W_cop - p_W_com;
    terms.free += w.m_z_free;
    terms.lever += d_W.x() * w.f_W.y() - d_W.y() * w.f_W.x();
  }
  return terms;
}

void YawBudgetTally::add(const TickRecord& r, bool steady) {
  const double h = r.h_z.h_z_total;
  if (have_previous_ && steady_previous_ && r.time > t_previous_) {
    const double rate = (h - h_previous_) / (r.time - t_previous_);
    const double residual = rate - terms_previous_.free - terms_previous_.lever;
    Sums& s = sums_[support_previous_];
    s.rate2 += rate * rate;
    s.free2 += terms_previous_.free * terms_previous_.free;
    s.lever2 += terms_previous_.lever * terms_previous_.lever;
    s.residual2 += residual * residual;
    s.free_rate += terms_previous_.free * rate;
    s.lever_rate += terms_previous_.lever * rate;
    ++s.ticks;
  }
  have_previous_ = true;
  t_previous_ = r.time;
  h_previous_ = h;
  terms_previous_ = yawTerms(r.wrench_meas, r.p_W_com);
  support_previous_ = r.contacts.stanceFoot() >= 0 ? 0 : 1;
  steady_previous_ = steady;
}

YawBudgetBySupport YawBudgetTally::result() const {
  YawBudgetBySupport out;
  const double nan = std::nan("");
  for (int k = 0; k < 2; ++k) {
    const Sums& s = sums_[k];
    YawBudget& b = out[k];
    b.ticks = s.ticks;
    const auto rms = [&s, nan](double sum2) { return s.ticks ? std::sqrt(sum2 / s.ticks) : nan; };
    b.rms_rate_Nm = rms(s.rate2);
    b.rms_free_Nm = rms(s.free2);
    b.rms_lever_Nm = rms(s.lever2);
    b.rms_residual_Nm = rms(s.residual2);
    b.free_share = s.rate2 > 0.0 ? s.free_rate / s.rate2 : nan;
    b.lever_share = s.rate2 > 0.0 ? s.lever_rate / s.rate2 : nan;
  }
  return out;
}

}  // namespace armswing::experiment
