// Where the whole-body vertical angular momentum's rate comes from: the ground's vertical moment
// about the whole-body COM c is, foot by foot, its free moment about its centre of pressure plus
// the lever of its horizontal force there,
//     dH_z/dt = Σ_feet [ m_z,free + ((p_cop − c) × f)_z ]
// (gravity acts at c; a push, perturb.*, is left in the residual). A foot can give a person's
// small free moment only where the horizontal forces' lever carries the rest of dH_z/dt. The tally
// pairs each tick's measured wrenches (the physics step's contact forces) with the momentum's
// change over that step, (H_z(k+1) − H_z(k))/Δt, and sums each term and its products over the
// steady-state ticks, single and double support apart. N·m; tallying does not allocate.
#pragma once

#include <array>

#include "experiment/walk_session.hpp"

namespace armswing::experiment {

// The budget's figures over one support kind's ticks.
struct YawBudget {
  // RMS of dH_z/dt, of the feet's summed free moments, of their horizontal forces' lever and of
  // the residual dH_z/dt − free − lever, N·m.
  double rms_rate_Nm = 0.0, rms_free_Nm = 0.0, rms_lever_Nm = 0.0, rms_residual_Nm = 0.0;
  // Shares of dH_z/dt each term carries: Σ term · dH_z/dt / Σ (dH_z/dt)². They add up to 1 less
  // the residual's share; a negative lever share means the horizontal forces turn the body
  // against its momentum's change and the feet's free moments must give more than all of it.
  double free_share = 0.0, lever_share = 0.0;
  // Ticks summed.
  long ticks = 0;
};

// The budget in single support ([0]) and in double support ([1]).
using YawBudgetBySupport = std::array<YawBudget, 2>;

// One tick's terms, N·m (see the header comment).
struct YawTerms {
  double free = 0.0, lever = 0.0;
};

// The feet's free moments and the lever of their horizontal forces about p_W_com, from measured
// wrenches (feet with no contact point carry nothing), N·m.
YawTerms yawTerms(const std::array<sim::FootWrench, 2>& wrench_W, const Eigen::Vector3d& p_W_com);

// Sums the budget tick by tick.
class YawBudgetTally {
 public:
  // Adds the tick `r`; `steady`: whether it lies in the steady state. The previous tick's wrenches
  // are paired with the momentum's change from it to `r` (a tick after a gap in time is not).
  void add(const TickRecord& r, bool steady);
  // The figures so far (NaN where no tick was summed).
  YawBudgetBySupport result() const;

 private:
  // Sums per support kind: Σ rate², free², lever², residual², free·rate, lever·rate; and ticks.
  struct Sums {
    double rate2 = 0.0, free2 = 0.0, lever2 = 0.0, residual2 = 0.0, free_rate = 0.0, lever_rate = 0.0;
    long ticks = 0;
  };
  std::array<Sums, 2> sums_{};
  // The previous tick: whether there was one, its time (s), H_z (N·m·s), terms, support kind and
  // whether it was steady.
  bool have_previous_ = false;
  double t_previous_ = 0.0, h_previous_ = 0.0;
  YawTerms terms_previous_;
  int support_previous_ = 0;
  bool steady_previous_ = false;
};

}  // namespace armswing::experiment
