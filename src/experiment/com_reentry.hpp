// The COM's forward target after single support on a heel or toe edge. There the forward COM row
// (com_x) is off and the body falls over the edge as a pendulum, leaving its plan by a little;
// taking the plan back at full task stiffness would ask for a CoP far behind the rear toe (a pull
// on the landing heel). So the forward target starts where the COM is and blends back to the
// plan. World frame W, SI units.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"
#include "wbc/task.hpp"

namespace armswing::experiment {

// Blends the forward COM target back to its plan each time the forward COM row comes back on.
class ComReentry {
 public:
  // Time over which the target returns to the plan, s.
  static constexpr double kBlend_s = 0.3;

  // For a model with `nv` velocities.
  explicit ComReentry(int nv);

  // Offsets ref.targets[com_x_index] (x, v, a on W x) at time t (s) when com_x has just come back
  // on; `robot` is at the tick's state. A t earlier than the last one starts over (a new run).
  // Allocation-free.
  void apply(double t, const robot::RobotView& robot, const wbc::TaskSpec& com_x, int com_x_index,
             wbc::TaskReference& ref);

 private:
  // 3×nv COM Jacobian buffer.
  Eigen::MatrixXd J_com_;
  // True while com_x is off.
  bool off_ = false;
  // Start of the current blend (s) and the COM's offset from its plan then (m, m/s).
  double t0_ = -std::numeric_limits<double>::infinity(), e0_ = 0.0, v0_ = 0.0;
  // The last time applied, s.
  double t_last_ = -std::numeric_limits<double>::infinity();
};

}  // namespace armswing::experiment
