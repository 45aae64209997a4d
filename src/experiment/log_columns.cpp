#include "experiment/log_columns.hpp"

#include <array>
#include <cmath>

namespace armswing::experiment {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// The contact schedule's name.
const char* supportName(const TickRecord& r) {
  switch (r.contacts.stanceFoot()) {
    case 0: return "left";
    case 1: return "right";
    default: return "double";
  }
}

// The controller's result of a tick.
const wbc::ControlResult& ctl(const TickRecord& r) { return *r.control; }

// Error of a paper task (m or rad; 0 while inactive).
double taskError(const TickRecord& r, WalkTask task) { return r.control->task_error[task]; }

// One of the record's body angles, deg.
double angle(const TickRecord& r, BodyAngle which) { return r.angles[which] * kRadToDeg; }

using R = const TickRecord&;

// The table. Frames: W (x forward, y left, z up); angles in degrees; the sole centre is each
// foot's sole reference point; "measured" is from MuJoCo's contacts, "predicted" from the
// controller (eq. 3).
const std::array kColumns = {
    LogColumn{"time", "s", "simulation time (state before the physics step)", 4, [](R r) { return r.time; }},
    LogColumn{"support", "–", "contact schedule: double, left or right (the stance foot)", 0, nullptr, supportName},
    LogColumn{"step", "–", "step index (0 before the first step)", 0, [](R r) { return double(r.step_index); }},
    LogColumn{"com_x", "m", "whole-body centre of mass, W x", 6, [](R r) { return r.p_W_com.x(); }},
    LogColumn{"com_y", "m", "whole-body centre of mass, W y", 6, [](R r) { return r.p_W_com.y(); }},
    LogColumn{"com_z", "m", "whole-body centre of mass, W z", 6, [](R r) { return r.p_W_com.z(); }},
    LogColumn{"com_ref_x", "m", "horizontal COM reference, W x", 6, [](R r) { return r.p_W_com_ref.x(); }},
    LogColumn{"com_ref_y", "m", "horizontal COM reference, W y", 6, [](R r) { return r.p_W_com_ref.y(); }},
    LogColumn{"zmp_ref_x", "m", "reference ZMP, W x", 6, [](R r) { return r.p_W_zmp_ref.x(); }},
    LogColumn{"zmp_ref_y", "m", "reference ZMP, W y", 6, [](R r) { return r.p_W_zmp_ref.y(); }},
    LogColumn{"foot_l_x", "m", "left sole centre, W x", 6, [](R r) { return r.p_W_sole[0].x(); }},
    LogColumn{"foot_l_y", "m", "left sole centre, W y", 6, [](R r) { return r.p_W_sole[0].y(); }},
    LogColumn{"foot_l_z", "m", "left sole centre, W z", 6, [](R r) { return r.p_W_sole[0].z(); }},
    LogColumn{"foot_r_x", "m", "right sole centre, W x", 6, [](R r) { return r.p_W_sole[1].x(); }},
    LogColumn{"foot_r_y", "m", "right sole centre, W y", 6, [](R r) { return r.p_W_sole[1].y(); }},
    LogColumn{"foot_r_z", "m", "right sole centre, W z", 6, [](R r) { return r.p_W_sole[1].z(); }},
    LogColumn{"foot_l_yaw", "deg", "left foot yaw about W z", 5, [](R r) { return r.yaw_foot[0] * kRadToDeg; }},
    LogColumn{"foot_r_yaw", "deg", "right foot yaw about W z", 5, [](R r) { return r.yaw_foot[1] * kRadToDeg; }},
    LogColumn{"pelvis_z", "m", "pelvis (hip-joint midpoint) height, W z", 6, [](R r) { return r.z_W_pelvis; }},
    LogColumn{"shoulder_flex_l", "deg", "left shoulder flexion, forward positive", 4,
              [](R r) { return r.shoulder_flex[0] * kRadToDeg; }},
    LogColumn{"shoulder_flex_r", "deg", "right shoulder flexion, forward positive", 4,
              [](R r) { return r.shoulder_flex[1] * kRadToDeg; }},
    LogColumn{"hip_flex_l", "deg", "left hip flexion, forward positive", 4, [](R r) { return r.hip_flex[0] * kRadToDeg; }},
    LogColumn{"hip_flex_r", "deg", "right hip flexion, forward positive", 4, [](R r) { return r.hip_flex[1] * kRadToDeg; }},
    LogColumn{"moment_z_l", "N·m", "left foot's vertical moment about its contact site, measured", 5,
              [](R r) { return r.momentZAtContact(0); }},
    LogColumn{"moment_z_r", "N·m", "right foot's vertical moment about its contact site, measured", 5,
              [](R r) { return r.momentZAtContact(1); }},
    LogColumn{"moment_z_pred_l", "N·m", "left foot's vertical moment about its contact site, predicted", 5,
              [](R r) { return r.momentZAtContact(0, true); }},
    LogColumn{"moment_z_pred_r", "N·m", "right foot's vertical moment about its contact site, predicted", 5,
              [](R r) { return r.momentZAtContact(1, true); }},
    LogColumn{"moment_z_free_l", "N·m", "left foot's free moment about its centre of pressure, measured", 5,
              [](R r) { return r.wrench_meas[0].m_z_free; }},
    LogColumn{"moment_z_free_r", "N·m", "right foot's free moment about its centre of pressure, measured", 5,
              [](R r) { return r.wrench_meas[1].m_z_free; }},
    LogColumn{"force_z_l", "N", "left foot's vertical ground force, measured", 3, [](R r) { return r.wrench_meas[0].f_W.z(); }},
    LogColumn{"force_z_r", "N", "right foot's vertical ground force, measured", 3, [](R r) { return r.wrench_meas[1].f_W.z(); }},
    LogColumn{"force_z_pred_l", "N", "left foot's vertical ground force, predicted", 3, [](R r) { return r.wrench_pred[0][wbc::kWrenchRowForceZ]; }},
    LogColumn{"force_z_pred_r", "N", "right foot's vertical ground force, predicted", 3, [](R r) { return r.wrench_pred[1][wbc::kWrenchRowForceZ]; }},
    LogColumn{"cop_l_x", "m", "left foot's centre of pressure, W x", 5, [](R r) { return r.wrench_meas[0].p_W_cop.x(); }},
    LogColumn{"cop_l_y", "m", "left foot's centre of pressure, W y", 5, [](R r) { return r.wrench_meas[0].p_W_cop.y(); }},
    LogColumn{"cop_r_x", "m", "right foot's centre of pressure, W x", 5, [](R r) { return r.wrench_meas[1].p_W_cop.x(); }},
    LogColumn{"cop_r_y", "m", "right foot's centre of pressure, W y", 5, [](R r) { return r.wrench_meas[1].p_W_cop.y(); }},
    LogColumn{"err_com", "m", "horizontal COM task error |x_d − x|", 6, [](R r) { return comTaskError(ctl(r).task_error); }},
    LogColumn{"err_swing_foot", "m", "swing sole position task error (0 in double support)", 6,
              [](R r) { return taskError(r, kTaskSwingPosL) + taskError(r, kTaskSwingPosR); }},
    LogColumn{"err_pelvis_ori", "deg", "pelvis orientation task error", 5,
              [](R r) { return taskError(r, kTaskPelvisOri) * kRadToDeg; }},
    LogColumn{"err_chest_ori", "deg", "chest (torso) orientation task error", 5,
              [](R r) { return taskError(r, kTaskChestOri) * kRadToDeg; }},
    LogColumn{"err_head_ori", "deg", "head orientation task error", 5, [](R r) { return taskError(r, kTaskHeadOri) * kRadToDeg; }},
    LogColumn{"err_pelvis_z", "m", "pelvis height task error", 6, [](R r) { return taskError(r, kTaskPelvisZ); }},
    LogColumn{"err_swing_ori", "deg", "swing sole orientation task error (0 in double support)", 5,
              [](R r) { return (taskError(r, kTaskSwingOriL) + taskError(r, kTaskSwingOriR)) * kRadToDeg; }},
    LogColumn{"saturated", "–", "joints whose torque was clipped to its motor limit", 0,
              [](R r) { return double(ctl(r).saturated); }},
    LogColumn{"joint_limits", "–", "joints pressed against a range limit (forces the controller does not model)", 0,
              [](R r) { return double(r.joint_limits_active); }},
    LogColumn{"push_x", "N", "external push on the perturb.body, W x (0 outside the push)", 1,
              [](R r) { return r.f_W_push.x(); }},
    LogColumn{"push_y", "N", "external push on the perturb.body, W y (0 outside the push)", 1,
              [](R r) { return r.f_W_push.y(); }},
    LogColumn{"contact_l", "–", "left foot's planned contact phase: none, heel, flat or toe", 0, nullptr,
              [](R r) { return gait::toString(r.contacts.foot[0]); }},
    LogColumn{"contact_r", "–", "right foot's planned contact phase: none, heel, flat or toe", 0, nullptr,
              [](R r) { return gait::toString(r.contacts.foot[1]); }},
    LogColumn{"knee_flex_l", "deg", "left knee flexion (joint knee_l), flexion positive (shank back)", 4,
              [](R r) { return angle(r, kKneeFlexL); }},
    LogColumn{"knee_flex_r", "deg", "right knee flexion (joint knee_r), flexion positive (shank back)", 4,
              [](R r) { return angle(r, kKneeFlexR); }},
    LogColumn{"ankle_flex_l", "deg", "left ankle flexion (joint ankle_flex_l), dorsiflexion (toe up) positive", 4,
              [](R r) { return angle(r, kAnkleFlexL); }},
    LogColumn{"ankle_flex_r", "deg", "right ankle flexion (joint ankle_flex_r), dorsiflexion (toe up) positive", 4,
              [](R r) { return angle(r, kAnkleFlexR); }},
    LogColumn{"foot_l_pitch", "deg", "left sole's pitch to the floor, asin(x_W_foot·z), toe up positive", 4,
              [](R r) { return angle(r, kFootPitchL); }},
    LogColumn{"foot_r_pitch", "deg", "right sole's pitch to the floor, asin(x_W_foot·z), toe up positive", 4,
              [](R r) { return angle(r, kFootPitchR); }},
    LogColumn{"shoulder_abd_l", "deg", "left shoulder abduction (−shoulder_add_l), arm away from the side positive",
              4, [](R r) { return angle(r, kShoulderAbdL); }},
    LogColumn{"shoulder_abd_r", "deg", "right shoulder abduction (−shoulder_add_r), arm away from the side positive",
              4, [](R r) { return angle(r, kShoulderAbdR); }},
    LogColumn{"shoulder_rot_l", "deg", "left shoulder rotation (shoulder_rot_l), internal rotation positive", 4,
              [](R r) { return angle(r, kShoulderRotL); }},
    LogColumn{"shoulder_rot_r", "deg", "right shoulder rotation (shoulder_rot_r), internal rotation positive", 4,
              [](R r) { return angle(r, kShoulderRotR); }},
    LogColumn{"elbow_flex_l", "deg", "left elbow flexion (joint elbow_l), flexion positive (forearm forward)", 4,
              [](R r) { return angle(r, kElbowFlexL); }},
    LogColumn{"elbow_flex_r", "deg", "right elbow flexion (joint elbow_r), flexion positive (forearm forward)", 4,
              [](R r) { return angle(r, kElbowFlexR); }},
    LogColumn{"pelvis_yaw", "deg", "pelvis yaw about W z (atan2 of its x axis), turning left positive", 4,
              [](R r) { return angle(r, kPelvisYaw); }},
    LogColumn{"chest_yaw", "deg", "chest (torso body) yaw about W z (atan2 of its x axis), turning left positive", 4,
              [](R r) { return angle(r, kChestYaw); }},
    // The vertical angular-momentum budget (angular_momentum.hpp); docs/against_people.md lists these.
    LogColumn{"hz_legs", "N·m·s",
              "legs' (thighs, shanks, feet) angular momentum about the vertical through the whole-body COM, W z", 6,
              [](R r) { return r.h_z.h_z_group[kGroupLegs]; }},
    LogColumn{"hz_arms", "N·m·s",
              "arms' (upper arms, forearms, hands) angular momentum about the vertical through the whole-body COM, W z",
              6, [](R r) { return r.h_z.h_z_group[kGroupArms]; }},
    LogColumn{"hz_trunk", "N·m·s",
              "trunk's (pelvis, torso, head) angular momentum about the vertical through the whole-body COM, W z", 6,
              [](R r) { return r.h_z.h_z_group[kGroupTrunk]; }},
    LogColumn{"hz_total", "N·m·s",
              "whole body's angular momentum about the vertical through its COM, W z (hz_legs + hz_arms + hz_trunk)", 6,
              [](R r) { return r.h_z.h_z_total; }},
    LogColumn{"hz_segments_abs", "N·m·s",
              "sum over the bodies of the absolute value of each one's angular momentum about that vertical (before they cancel)",
              6,
              [](R r) { return r.h_z.h_z_abs_segments; }},
    LogColumn{"stride", "–", "stride index: steps 2k − 1 and 2k form stride k (0 before the first step)", 0,
              [](R r) { return double((r.step_index + 1) / 2); }},
    LogColumn{"force_x_l", "N", "left foot's horizontal ground force, measured, W x", 3, [](R r) { return r.wrench_meas[0].f_W.x(); }},
    LogColumn{"force_y_l", "N", "left foot's horizontal ground force, measured, W y", 3, [](R r) { return r.wrench_meas[0].f_W.y(); }},
    LogColumn{"force_x_r", "N", "right foot's horizontal ground force, measured, W x", 3, [](R r) { return r.wrench_meas[1].f_W.x(); }},
    LogColumn{"force_y_r", "N", "right foot's horizontal ground force, measured, W y", 3, [](R r) { return r.wrench_meas[1].f_W.y(); }},
    LogColumn{"com_vx", "m/s", "whole-body COM velocity, W x", 5, [](R r) { return r.h_z.v_W_com.x(); }},
    LogColumn{"com_vy", "m/s", "whole-body COM velocity, W y", 5, [](R r) { return r.h_z.v_W_com.y(); }},
    LogColumn{"hand_l_x", "m", "left hand's centre of mass, W x", 5, [](R r) { return r.p_W_hand[0].x(); }},
    LogColumn{"hand_l_y", "m", "left hand's centre of mass, W y", 5, [](R r) { return r.p_W_hand[0].y(); }},
    LogColumn{"hand_l_z", "m", "left hand's centre of mass, W z", 5, [](R r) { return r.p_W_hand[0].z(); }},
    LogColumn{"hand_r_x", "m", "right hand's centre of mass, W x", 5, [](R r) { return r.p_W_hand[1].x(); }},
    LogColumn{"hand_r_y", "m", "right hand's centre of mass, W y", 5, [](R r) { return r.p_W_hand[1].y(); }},
    LogColumn{"hand_r_z", "m", "right hand's centre of mass, W z", 5, [](R r) { return r.p_W_hand[1].z(); }},
};

}  // namespace

std::span<const LogColumn> logColumns() { return kColumns; }

void writeLogHeader(std::FILE* f) {
  for (size_t i = 0; i < kColumns.size(); ++i) std::fprintf(f, "%s%s", i ? "," : "", kColumns[i].name);
  std::fputc('\n', f);
}

void writeLogRow(std::FILE* f, const TickRecord& r, CsvRow& row) {
  row.clear();
  for (const LogColumn& c : kColumns) {
    if (c.text) {
      row.text(c.text(r));
    } else if (c.decimals == 0) {
      row.integer(static_cast<int>(c.value(r)));
    } else {
      row.number(c.value(r), c.decimals);
    }
  }
  row.write(f);
}

std::string logColumnsMarkdown() {
  std::string out = "| column | unit | meaning |\n|---|---|---|\n";
  for (const LogColumn& c : kColumns) out += std::string("| `") + c.name + "` | " + c.unit + " | " + c.meaning + " |\n";
  return out;
}

}  // namespace armswing::experiment
