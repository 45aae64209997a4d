// The human body: anthropometry (de Leva 1996) -> MJCF text. Knows nothing of the rest of armswing.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace armswing::model {

// Biological sex selects the de Leva table rows.
enum class Sex { Male, Female };

// Who the model is: stature and mass of the subject.
struct BodyParams {
  // Standing height (vertex to floor), m.
  double height_m = 1.75;
  // Total body mass, kg.
  double mass_kg = 73.0;
  // Which de Leva rows are used.
  Sex sex = Sex::Male;
};

// One actuated hinge joint of the model, in qpos/qvel order after the free joint.
struct JointSpec {
  // MJCF joint name, e.g. "hip_flex_l"; the motor has the same name.
  std::string name;
  // Anatomical range, rad (lower, upper).
  double range_lo_rad;
  double range_hi_rad;
  // Motor torque limit, N*m (symmetric).
  double torque_limit_Nm;
  // Nominal (quiet standing) angle used by the posture level, rad.
  double nominal_rad;
  // What a positive angle means anatomically, e.g. "flexion: the thigh swings forward".
  const char* positive;
};

// Names of the frames the controller uses. All are MJCF body or site names.
namespace names {
inline constexpr const char* kFloorGeom = "floor";
// The floor as three boxes along x — before, the patch of its own friction, after — whose tops
// replace the plane when a world has a patch (parked at z = −100 otherwise).
inline constexpr const char* kFloorBeforeGeom = "floor_before";
inline constexpr const char* kFloorPatchGeom = "floor_patch";
inline constexpr const char* kFloorAfterGeom = "floor_after";
inline constexpr const char* kRootJoint = "root";
inline constexpr const char* kPelvis = "pelvis";
inline constexpr const char* kTorso = "torso";
inline constexpr const char* kHead = "head";
inline constexpr const char* kFootL = "foot_l";
inline constexpr const char* kFootR = "foot_r";
// The hands.
inline constexpr const char* kHandL = "hand_l";
inline constexpr const char* kHandR = "hand_r";
// Sites at the centre of each sole (bottom face of the foot box), x forward, z up in the foot frame.
inline constexpr const char* kSoleSiteL = "sole_l";
inline constexpr const char* kSoleSiteR = "sole_r";
// Sites at the middle of each sole's heel and toe edges, axes as the sole's (the edge along y).
inline constexpr const char* kHeelSiteL = "heel_l";
inline constexpr const char* kHeelSiteR = "heel_r";
inline constexpr const char* kToeSiteL = "toe_l";
inline constexpr const char* kToeSiteR = "toe_r";
// Foot collision boxes.
inline constexpr const char* kFootGeomL = "foot_l_geom";
inline constexpr const char* kFootGeomR = "foot_r_geom";
}  // namespace names

// Everything the generator decided, for callers that need the numbers (tests, gait, reports).
struct HumanModel {
  // Complete MJCF document: the human plus a floor plane named "floor"; loads in mujoco-simulate.
  std::string mjcf;
  // Actuated joints in qpos order (26 of them); actuator i drives joints[i].
  std::vector<JointSpec> joints;
  // Sum of all segment masses, kg (equals BodyParams::mass_kg).
  double total_mass_kg;
  // Hip joint centre to ankle joint centre, straight leg, m.
  double leg_length_m;
  // Sole to ankle joint centre, m.
  double ankle_height_m;
  // Foot box size: length (heel to toe), width, m.
  double foot_length_m;
  double foot_width_m;
  // Lateral distance between the two hip joint centres, m.
  double hip_width_m;
};

// Builds the model for a subject; throws std::invalid_argument on parameters outside
// height 1.0-2.5 m, mass 20-200 kg. Reads the de Leva table from `deleva_csv_path`.
HumanModel buildHumanModel(const BodyParams& body,
                           const std::string& deleva_csv_path = ARMSWING_DATA_DIR "/de_leva_1996.csv");

// "male" / "female" <-> Sex.
std::string_view toString(Sex sex);
// "male" / "female" -> Sex; throws std::invalid_argument for anything else.
Sex sexFromString(std::string_view s);

}  // namespace armswing::model
