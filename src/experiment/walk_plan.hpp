// Planning a walk: the quiet-standing pose it starts from, the gait plan a config asks for on
// that standing model, and the multibody ZMP correction (dry runs of the controller along the
// plan), with what the last dry run predicts (PlanCheck) and whether the feet can carry the plan.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "experiment/arm_condition.hpp"
#include "experiment/config.hpp"
#include "gait/gait_plan.hpp"
#include "model/human_model.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing::experiment {

// What the last dry run of the plan predicts (the controller on its own model along the plan,
// ideal contacts, foot moment free): how closely the whole-body centre of pressure follows the
// reference ZMP, and whether the feet can carry it.
struct PlanCheck {
  // Largest |predicted CoP − reference ZMP|, m; ∞ when the dry run did not reach the plan's end.
  double cop_error_max_m = std::numeric_limits<double>::infinity();
  // Largest distance of the predicted CoP outside the support polygon (the soles' convex hull), m.
  double cop_outside_max_m = 0.0;
  // Where that largest distance is: time (s), contact schedule and step index.
  double t_outside_max = 0.0;
  gait::ContactSchedule contacts_at_max;
  int step_at_max = 0;
  // Empty when the dry run reached the plan's end; else why the controller stopped there.
  std::string failure;
};

// Distance the dry run's CoP may lie outside the support polygon for a plan to be walked, m.
inline constexpr double kPlanCopTolerance = 0.01;

// How far ahead of the rear foot the pelvis is at toe-off, in step lengths, for the standing
// crouch of gait.type: 1 for Static (the COM is over the front foot), 0.75 for Dynamic (it lags).
double pelvisLeadAtToeOff(GaitType type);

// Puts `d` in the quiet-standing pose the walk starts from, at rest (mj_forward done): feet at
// ±gait.step_width/2, arms as the arm condition poses them, knees bent to gait.leg_extension, and
// (flat feet) low enough that the rear knee keeps 3% of its length in reserve at toe-off
// (pelvisLeadAtToeOff); rolling feet reach the step on their toes. Returns the pelvis height, W z, m.
// Throws ConfigError when no such pose exists.
double standForWalk(const Config& config, const model::HumanModel& human, const ArmCondition& arms, const mjModel* m,
                    mjData* d);

// The gait parameters for the standing model: the config's gait.* keys, the feet, COM and its
// height from `robot` (updated to `d`), the model's |g|, foot length and the swing-leg ZMP gain.
// `sole_sites`: the left and right sole site ids.
gait::GaitParams gaitParams(const Config::Gait& gait, const model::HumanModel& human, const mjModel* m, const mjData* d,
                            const robot::RobotView& robot, const std::array<int, 2>& sole_sites);

// The walk's own reference filling: samples `plan` at t (s) into the reference the controller
// reads (DryRunRig::reference), and returns the plan sample it used.
using FillReference = std::function<const gait::GaitSample&(const gait::GaitPlan& plan, double t)>;

// What the dry runs use; nothing owned.
struct DryRunRig {
  // The model the controller is built for.
  const mjModel* m;
  // The robot view the controller reads (the dry runs move it along the plan).
  robot::RobotView& robot;
  // The controller, foot moment free.
  wbc::WholeBodyController& controller;
  // The reference `fill` writes and the controller tracks.
  const wbc::TaskReference& reference;
  // The walk's reference filling.
  FillReference fill;
  // Left and right sole site ids.
  std::array<int, 2> sole_sites;
  // Sole size (for the support polygon), m.
  double foot_length_m, foot_width_m;
  // Control period, s.
  double timestep_s;
};

// A plan to walk and its dry run.
struct CorrectedPlan {
  // The plan (never null).
  std::unique_ptr<gait::GaitPlan> plan;
  // The dry run of that plan (its CoP error before the plan's own correction).
  PlanCheck check;
};

// How a dry run steps: tick by tick as the simulation integrates (semi-implicit Euler), or coarse:
// explicit midpoint steps over two plan samples (2 plan_dt), every evaluation at a plan sample on
// the tick grid, and ticks across each contact change (a fifth of the controller evaluations).
enum class DryRunStep { Tick, Coarse };

// Runs the controller along `plan` on its own model (ideal contacts, state integrated from qpos0
// at rest). Returns, every plan_dt, predicted whole-body CoP − reference ZMP (W, m), and fills
// `check` (a run that stops early has an infinite CoP error). Leaves `rig.robot` at its last state.
std::vector<Eigen::Vector2d> dryRun(const gait::GaitPlan& plan, const mjtNum* qpos0, const DryRunRig& rig,
                                    PlanCheck& check, DryRunStep stepping);

// Defect correction of the planned ZMP (flat feet): a dry run of `plan` (whose parameters `gp` are)
// found its CoP off the reference by `error` (W, m, one per plan sample), so the cart-table ZMP
// p − (z_c/g) p̈ of the plan's COM should move by −error. The preview does not pass an offset
// through unchanged (it smooths what a jerk-limited COM cannot follow), so gp.zmp_offset (resized
// to error's length by the caller) is solved for on the plan alone: a few Richardson iterations
// offset += target − cart-table ZMP, each one GaitPlan built, none a dry run. Sample 0's cart-table
// ZMP is the initial state's, which no offset moves; its offset instead sets the first jerk and is
// solved for sample 1's target (one more plan built, for the sensitivity).
void shiftCartTableZmp(gait::GaitParams& gp, const gait::GaitPlan& plan, const std::vector<Eigen::Vector2d>& error);

// Multibody ZMP correction: dry-runs (coarse) the controller along `first` from `qpos0` at rest, and
// moves the planned cart-table ZMP by the CoP error it predicts (flat feet: shiftCartTableZmp;
// rolling feet: the preview's input, by at most 5 cm per pass and axis), until the whole-body CoP
// follows ZMP_ref. Every corrected plan is dry-run again; one that makes the error larger is not
// kept. Returns the best plan and its dry run (tick by tick when the coarse one finds the plan
// infeasible). Leaves `rig.robot` at a dry run's last state.
CorrectedPlan correctPlan(std::unique_ptr<gait::GaitPlan> first, const mjtNum* qpos0,
                          const DryRunRig& rig);

// Empty if the feet can carry the plan (the dry run finished and its CoP stays within
// kPlanCopTolerance of the support polygon); else what makes it infeasible, in words.
std::string planInfeasibility(const PlanCheck& check, const gait::GaitParams& params);

// The controller's status in words (a dry run's or a walk's failure reason).
const char* controlStatusText(wbc::ControlStatus s);

}  // namespace armswing::experiment
