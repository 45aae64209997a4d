// Shared test set-up: the walk's task stack (experiment/walk_tasks) and named contact sets of
// every contact type, for the controller and contact-space identity tests.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/walk_tasks.hpp"
#include "robot/robot_view.hpp"
#include "wbc/controller.hpp"

namespace armswing::test {

// The contact-set names the identity tests run over: the paper's flat soles (fast path), a line
// or point contact alone (general path), and mixed pairs (fast and general paths).
inline const std::vector<std::string> kPaperContactSets{"Double", "Left", "Right"};
// HeelHeel: both heel edges, nearly on one line (the feet side by side, perturbed): the chosen rows
// at a reciprocal condition of 0.011 (ToeHeel: 0.071).
inline const std::vector<std::string> kAllContactSets{"Double",    "Left",     "Right",     "HeelLeft",
                                                      "ToeRight",  "PointLeft", "HeelFlat",  "ToeHeel",
                                                      "HeelHeel",  "PointFlat", "PointPoint"};
// The single-contact sets among them (one foot carries the body).
inline const std::vector<std::string> kSingleContactSets{"Left", "Right", "HeelLeft", "ToeRight", "PointLeft"};

// The contact set of a name in kAllContactSets; throws std::invalid_argument for another name.
inline wbc::ContactSet contactSetNamed(const experiment::WalkFrames& f, const std::string& name) {
  using wbc::ContactType;
  const wbc::Contact none{}, flatL{ContactType::Sole6, f.sole_site[0]}, flatR{ContactType::Sole6, f.sole_site[1]},
      heelL{ContactType::Line5, f.heel_site[0]}, heelR{ContactType::Line5, f.heel_site[1]},
      toeL{ContactType::Line5, f.toe_site[0]}, toeR{ContactType::Line5, f.toe_site[1]},
      pointL{ContactType::Point3, f.heel_site[0]}, pointToeL{ContactType::Point3, f.toe_site[0]},
      pointR{ContactType::Point3, f.heel_site[1]};
  if (name == "Double") return {flatL, flatR};
  if (name == "Left") return {flatL, none};
  if (name == "Right") return {none, flatR};
  if (name == "HeelLeft") return {heelL, none};
  if (name == "ToeRight") return {none, toeR};
  if (name == "PointLeft") return {pointL, none};
  if (name == "HeelFlat") return {heelL, flatR};
  if (name == "ToeHeel") return {toeL, heelR};
  if (name == "HeelHeel") return {heelL, heelR};
  if (name == "PointFlat") return {pointL, flatR};
  if (name == "PointPoint") return {pointToeL, pointR};
  throw std::invalid_argument("no test contact set '" + name + "'");
}

// Every named contact set, for the controller's constructor.
inline std::vector<wbc::ContactSet> allNamedContactSets(const experiment::WalkFrames& f) {
  std::vector<wbc::ContactSet> sets;
  for (const std::string& name : kAllContactSets) sets.push_back(contactSetNamed(f, name));
  return sets;
}

// A controller with the paper's tasks and every named contact set.
inline std::unique_ptr<wbc::WholeBodyController> makePaperController(const robot::RobotView& view,
                                                                     const experiment::WalkFrames& f,
                                                                     const Eigen::VectorXd& q_nominal,
                                                                     const Eigen::VectorXd& torque_limit,
                                                                     const Eigen::VectorXd& range_margin,
                                                                     const wbc::Gains& gains = {}) {
  return std::make_unique<wbc::WholeBodyController>(view, experiment::walkTasks(f), allNamedContactSets(f),
                                                    f.sole_site, q_nominal, torque_limit, range_margin, gains);
}

// A reference in contact set `set` that holds the current pose: COM, pelvis height and the
// orientations where they are, the swing soles `lift` (m) above where they are, level as they are.
inline wbc::TaskReference holdReference(const wbc::WholeBodyController& ctrl, const robot::RobotView& view,
                                        const experiment::WalkFrames& f, const wbc::ContactSet& set,
                                        double lift = 0.01) {
  using namespace experiment;
  wbc::TaskReference ref = ctrl.makeReference();
  ref.contacts = set;
  ref.targets[kTaskComX].x[0] = view.p_W_com().x();
  ref.targets[kTaskComY].x[0] = view.p_W_com().y();
  ref.targets[kTaskPelvisZ].x[0] = view.p_W_body(f.pelvis).z();
  ref.targets[kTaskPelvisOri].R = view.R_W_body(f.pelvis);
  ref.targets[kTaskChestOri].R = view.R_W_body(f.torso);
  ref.targets[kTaskHeadOri].R = view.R_W_body(f.head);
  for (int foot = 0; foot < 2; ++foot) {
    ref.targets[foot == 0 ? kTaskSwingPosL : kTaskSwingPosR].x =
        view.p_W_site(f.sole_site[foot]) + Eigen::Vector3d(0.0, 0.0, lift);
    ref.targets[foot == 0 ? kTaskSwingOriL : kTaskSwingOriR].R = view.R_W_site(f.sole_site[foot]);
  }
  return ref;
}

}  // namespace armswing::test
