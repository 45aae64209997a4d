// The outputs reference's joint table: every hinge of the human model (the joint columns of
// qpos.csv, the actuators of torques) with its axis, range, torque limit and what a positive
// angle means, read from the model MuJoCo compiles.
#pragma once

#include <string>

namespace armswing::experiment {

// The joints of the default body (1.75 m, 73 kg, male) as a markdown table: name, axis (in the
// parent body's frame, which is W at the zero pose: x forward, y left, z up), range (deg),
// torque limit (N·m) and the anatomical meaning of a positive angle.
std::string jointReferenceMarkdown();

}  // namespace armswing::experiment
