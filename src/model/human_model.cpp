// The human body generator: de Leva 1996 anthropometry -> a 15-body, 26-hinge MJCF model.
//
// Frames (world, and every body at the zero pose): x forward, y left, z up. Every body's frame is
// aligned with the world at the zero pose (upright, arms hanging, feet flat, toes forward), so
// hinge axes below are world directions at the zero pose.
//
// Sign conventions (positive rotation about the listed axis, right-hand rule):
//   hip_flex, shoulder_flex, elbow   about -y : segment swings forward (elbow: forearm forward/up)
//   knee                             about +y : knee flexion (shank goes back)
//   ankle_flex                       about -y : dorsiflexion (toes up)
//   lumbar_flex, neck_flex           about +y : bending forward
//   hip_add, shoulder_add, ankle_inv about -x (left) / +x (right) : toward the midline
//                                    (adduction; inversion = sole turns toward the midline)
//   hip_rot, shoulder_rot            about -z (left) / +z (right) : internal rotation
//   lumbar_bend, neck_bend           about -x : leaning to the left (rotating +z about +x gives -y)
//   lumbar_rot, neck_rot             about +z : turning to the left
#include "model/human_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace armswing::model {
namespace {

// One row of de Leva's Table 4 (lengths of the reference subject, fractions dimensionless).
struct DeLevaRow {
  double length_m;
  double mass_frac;
  double com_frac;
  double r_sag;
  double r_trans;
  double r_long;
};

// Reference subject statures of de Leva's table, m.
constexpr double kRefHeightMale = 1.741;
constexpr double kRefHeightFemale = 1.735;
// Reference subject of the torque limits, kg and m.
constexpr double kTorqueRefMass = 73.0;
constexpr double kTorqueRefHeight = 1.75;
// Geometry ratios relative to stature (from the 1.75 m reference: hips 0.17 m, shoulders 0.36 m).
constexpr double kAnkleHeightPerHeight = 0.039;
constexpr double kHipWidthPerHeight = 0.17 / 1.75;
constexpr double kShoulderWidthPerHeight = 0.36 / 1.75;
constexpr double kFootWidthPerLength = 0.38;
// Ankle joint position along the foot, fraction of the foot length from the heel.
constexpr double kAnkleFromHeel = 0.25;

// Degrees to radians.
constexpr double deg(double d) { return d * std::numbers::pi / 180.0; }

// Splits one CSV line at commas (no quoting in this table).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

// Parses a number from a CSV cell, naming the file and line on failure.
double parseNumber(const std::string& cell, const std::string& path, int line_no) {
  try {
    std::size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used != cell.size() && cell.find_first_not_of(" \t\r", used) != std::string::npos) throw 0;
    return v;
  } catch (...) {
    throw std::runtime_error("de Leva table " + path + " line " + std::to_string(line_no) +
                             ": bad number '" + cell + "'");
  }
}

// Reads the rows of one sex from the de Leva CSV, keyed by segment name; skips '#' lines.
std::map<std::string, DeLevaRow> readDeLeva(const std::string& path, Sex sex) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open de Leva table: " + path);
  std::map<std::string, DeLevaRow> rows;
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {  // the first non-comment line is the column header
      header_seen = true;
      continue;
    }
    const auto c = splitCsv(line);
    if (c.size() != 9)
      throw std::runtime_error("de Leva table " + path + " line " + std::to_string(line_no) +
                               ": expected 9 columns, got " + std::to_string(c.size()));
    if (c[1] != toString(sex)) continue;
    rows[c[0]] = DeLevaRow{parseNumber(c[3], path, line_no), parseNumber(c[4], path, line_no),
                           parseNumber(c[5], path, line_no), parseNumber(c[6], path, line_no),
                           parseNumber(c[7], path, line_no), parseNumber(c[8], path, line_no)};
  }
  return rows;
}

// Looks up a segment row, naming the file if it is missing.
const DeLevaRow& row(const std::map<std::string, DeLevaRow>& rows, const std::string& seg,
                     const std::string& path) {
  const auto it = rows.find(seg);
  if (it == rows.end()) throw std::runtime_error("de Leva table " + path + ": no row '" + seg + "'");
  return it->second;
}

// Formats a number for MJCF, round-trip exact.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buf;
}

// Formats a 3-vector "x y z".
std::string v3(double x, double y, double z) { return num(x) + " " + num(y) + " " + num(z); }

// Mass properties of a body in its own frame: mass, COM, diagonal inertia about the COM.
struct Inertial {
  double mass = 0;
  double pos[3] = {0, 0, 0};
  double diag[3] = {0, 0, 0};
};

// Inertial of a de Leva segment lying along the body's z axis, COM at z = com_z; r_sag -> x,
// r_trans -> y, r_long -> z (de Leva's sagittal/transverse labels are ambiguous; the two differ little).
Inertial verticalSegment(double mass, double len, double com_z, const DeLevaRow& r) {
  Inertial in;
  in.mass = mass;
  in.pos[2] = com_z;
  in.diag[0] = mass * std::pow(r.r_sag * len, 2);
  in.diag[1] = mass * std::pow(r.r_trans * len, 2);
  in.diag[2] = mass * std::pow(r.r_long * len, 2);
  return in;
}

// Combines two inertials whose COMs lie on the z axis into one (parallel-axis theorem).
Inertial combineOnZ(const Inertial& a, const Inertial& b) {
  Inertial c;
  c.mass = a.mass + b.mass;
  c.pos[2] = (a.mass * a.pos[2] + b.mass * b.pos[2]) / c.mass;
  const double da = a.pos[2] - c.pos[2], db = b.pos[2] - c.pos[2];
  for (int k = 0; k < 2; ++k)
    c.diag[k] = a.diag[k] + b.diag[k] + a.mass * da * da + b.mass * db * db;
  c.diag[2] = a.diag[2] + b.diag[2];
  return c;
}

// The <inertial .../> element of an Inertial.
std::string inertialXml(const Inertial& in) {
  return "<inertial pos=\"" + v3(in.pos[0], in.pos[1], in.pos[2]) + "\" mass=\"" + num(in.mass) +
         "\" diaginertia=\"" + v3(in.diag[0], in.diag[1], in.diag[2]) + "\"/>";
}

// The <joint .../> element of a hinge with its range in radians.
std::string hingeXml(const JointSpec& j, double ax, double ay, double az) {
  return "<joint name=\"" + j.name + "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" + v3(ax, ay, az) +
         "\" limited=\"true\" range=\"" + num(j.range_lo_rad) + " " + num(j.range_hi_rad) + "\"/>";
}

// Checks a subject parameter range and throws std::invalid_argument naming it.
void checkRange(const char* name, double v, double lo, double hi, const char* unit) {
  if (!(v >= lo && v <= hi)) {
    std::ostringstream msg;
    msg << "buildHumanModel: " << name << " = " << v << " " << unit << " is outside the allowed range ["
        << lo << ", " << hi << "] " << unit;
    throw std::invalid_argument(msg.str());
  }
}

// The 26 hinge joints in qpos order with ranges, torque limits (scaled) and nominal angles.
std::vector<JointSpec> jointSpecs(double torque_scale) {
  struct Base {
    const char* name;
    double lo_deg, hi_deg, torque, nominal;
    const char* positive;
  };
  const Base leg[] = {{"hip_flex", -30, 120, 250, 0, "flexion: the thigh swings forward"},
                      {"hip_add", -45, 30, 200, 0, "adduction: the thigh moves toward the midline"},
                      {"hip_rot", -45, 45, 100, 0, "internal rotation of the thigh"},
                      {"knee", -5, 150, 250, 0, "flexion: the shank swings back"},
                      {"ankle_flex", -50, 40, 200, 0, "dorsiflexion: the toes go up"},
                      {"ankle_inv", -25, 35, 100, 0, "inversion: the sole turns toward the midline"}};
  const Base spine[] = {{"lumbar_flex", -30, 60, 250, 0, "the torso bends forward"},
                        {"lumbar_bend", -30, 30, 250, 0, "the torso leans to the left"},
                        {"lumbar_rot", -40, 40, 150, 0, "the torso turns to the left"},
                        {"neck_flex", -60, 70, 50, 0, "the head bends forward"},
                        {"neck_bend", -45, 45, 50, 0, "the head leans to the left"},
                        {"neck_rot", -80, 80, 50, 0, "the head turns to the left"}};
  const Base arm[] = {{"shoulder_flex", -60, 180, 100, 0, "flexion: the arm swings forward"},
                      {"shoulder_add", -150, 30, 100, 0, "adduction: the arm moves toward the side (abduction is −)"},
                      {"shoulder_rot", -90, 90, 60, 0, "internal rotation of the upper arm"},
                      {"elbow", 0, 150, 60, 0.35, "flexion: the forearm swings forward and up"}};
  std::vector<JointSpec> out;
  const auto add = [&](const Base& b, const std::string& suffix) {
    out.push_back(JointSpec{std::string(b.name) + suffix, deg(b.lo_deg), deg(b.hi_deg),
                            b.torque * torque_scale, b.nominal, b.positive});
  };
  for (const char* side : {"_l", "_r"})
    for (const auto& b : leg) add(b, side);
  for (const auto& b : spine) add(b, "");
  for (const char* side : {"_l", "_r"})
    for (const auto& b : arm) add(b, side);
  return out;
}

// The body's dimensions (m, world z at the zero pose), inertials (body frames) and geom radii (m).
struct BodyDims {
  double height_m, mass_kg;
  // Segment lengths.
  double len_head_m, len_lower_trunk_m, len_upper_arm_m, len_forearm_m, len_hand_m;
  double len_thigh_m, len_shank_m, len_foot_m;
  // Sole to ankle joint centre; hip and shoulder joint spacing; foot box width.
  double ankle_height_m, hip_width_m, shoulder_width_m, foot_width_m;
  // Vertical stack: mid hip joint centre (pelvis origin), lumbar joint (torso origin), shoulder
  // joints (suprasternale), neck joint (C7).
  double z_hip_m, z_omph_m, z_supra_m, z_neck_m;
  // Vertex above the neck joint.
  double head_top_m;
  Inertial pelvis, torso, head, upper_arm, forearm, hand, thigh, shank, foot;
  double r_pelvis_m, r_torso_m, r_shoulders_m, r_head_m;
  double r_upper_arm_m, r_forearm_m, r_hand_m, r_thigh_m, r_shank_m;
};

// Dimensions and inertials of a subject from de Leva's rows, scaled by stature and mass.
BodyDims bodyDims(const BodyParams& body, const std::string& deleva_csv_path) {
  const auto rows = readDeLeva(deleva_csv_path, body.sex);
  const auto R = [&](const char* seg) -> const DeLevaRow& { return row(rows, seg, deleva_csv_path); };
  const DeLevaRow &head = R("head"), &head_c7 = R("head_c7"), &upper_trunk = R("upper_trunk"),
                  &mid_trunk = R("mid_trunk"), &lower_trunk = R("lower_trunk"), &upper_arm = R("upper_arm"),
                  &forearm = R("forearm"), &hand = R("hand"), &thigh = R("thigh"), &shank = R("shank_ajc"),
                  &foot = R("foot");

  BodyDims d;
  const double H = body.height_m, M = body.mass_kg;
  d.height_m = H;
  d.mass_kg = M;
  const double s = H / (body.sex == Sex::Male ? kRefHeightMale : kRefHeightFemale);

  // Masses: fractions normalized over the segments used so they sum to the body mass.
  const double frac_sum = head.mass_frac + upper_trunk.mass_frac + mid_trunk.mass_frac + lower_trunk.mass_frac +
                          2 * (upper_arm.mass_frac + forearm.mass_frac + hand.mass_frac + thigh.mass_frac +
                               shank.mass_frac + foot.mass_frac);
  const auto mass = [&](const DeLevaRow& r) { return r.mass_frac / frac_sum * M; };

  // Lengths, m.
  const double L_head = head.length_m * s, L_head_c7 = head_c7.length_m * s;
  const double L_ut = upper_trunk.length_m * s, L_mt = mid_trunk.length_m * s, L_lt = lower_trunk.length_m * s;
  const double L_ua = upper_arm.length_m * s, L_fa = forearm.length_m * s, L_hand = hand.length_m * s;
  const double L_th = thigh.length_m * s, L_sh = shank.length_m * s, L_foot = foot.length_m * s;
  const double h_ankle = kAnkleHeightPerHeight * H;
  d.len_head_m = L_head; d.len_lower_trunk_m = L_lt; d.len_upper_arm_m = L_ua; d.len_forearm_m = L_fa;
  d.len_hand_m = L_hand; d.len_thigh_m = L_th; d.len_shank_m = L_sh; d.len_foot_m = L_foot;
  d.ankle_height_m = h_ankle;
  d.hip_width_m = kHipWidthPerHeight * H; d.shoulder_width_m = kShoulderWidthPerHeight * H;
  d.foot_width_m = kFootWidthPerLength * L_foot;

  // Vertical stack (world z at the zero pose).
  d.z_hip_m = h_ankle + L_sh + L_th;
  d.z_omph_m = d.z_hip_m + L_lt;
  d.z_supra_m = d.z_omph_m + L_mt + L_ut;
  d.z_neck_m = std::max(d.z_supra_m, H - L_head_c7);
  const double z_vertex = H;

  // Inertials in body frames (de Leva com_frac measured from the first named endpoint).
  d.pelvis = verticalSegment(mass(lower_trunk), L_lt, L_lt * (1 - lower_trunk.com_frac), lower_trunk);
  d.torso = combineOnZ(verticalSegment(mass(mid_trunk), L_mt, L_mt * (1 - mid_trunk.com_frac), mid_trunk),
                       verticalSegment(mass(upper_trunk), L_ut, L_mt + L_ut * (1 - upper_trunk.com_frac), upper_trunk));
  d.head_top_m = z_vertex - d.z_neck_m;
  d.head = verticalSegment(mass(head), L_head, d.head_top_m - head.com_frac * L_head, head);
  d.upper_arm = verticalSegment(mass(upper_arm), L_ua, -upper_arm.com_frac * L_ua, upper_arm);
  d.forearm = verticalSegment(mass(forearm), L_fa, -forearm.com_frac * L_fa, forearm);
  d.hand = verticalSegment(mass(hand), L_hand, -hand.com_frac * L_hand, hand);
  d.thigh = verticalSegment(mass(thigh), L_th, -thigh.com_frac * L_th, thigh);
  d.shank = verticalSegment(mass(shank), L_sh, -shank.com_frac * L_sh, shank);
  Inertial& in_foot = d.foot;  // long axis along x: r_long -> x, r_trans -> y, r_sag -> z
  in_foot.mass = mass(foot);
  in_foot.pos[0] = (foot.com_frac - kAnkleFromHeel) * L_foot;
  in_foot.pos[2] = -h_ankle / 2;
  in_foot.diag[0] = in_foot.mass * std::pow(foot.r_long * L_foot, 2);
  in_foot.diag[1] = in_foot.mass * std::pow(foot.r_trans * L_foot, 2);
  in_foot.diag[2] = in_foot.mass * std::pow(foot.r_sag * L_foot, 2);

  // Geom radii of the 1.75 m reference, scaled by stature.
  const double g = H / 1.75;
  d.r_pelvis_m = 0.08 * g; d.r_torso_m = 0.11 * g; d.r_shoulders_m = 0.05 * g; d.r_head_m = L_head / 2;
  d.r_upper_arm_m = 0.04 * g; d.r_forearm_m = 0.033 * g; d.r_hand_m = 0.03 * g;
  d.r_thigh_m = 0.06 * g; d.r_shank_m = 0.045 * g;
  return d;
}

// The joint named `name` among `joints`; throws std::logic_error if there is none.
const JointSpec& jointNamed(const std::vector<JointSpec>& joints, const std::string& name) {
  for (const auto& j : joints)
    if (j.name == name) return j;
  throw std::logic_error("no joint " + name);
}

// The document's opening up to the floor geoms: compiler, options, defaults, light and floors.
void writeHeaderAndFloor(std::ostream& x, Sex sex, const BodyDims& d) {
  x << "<mujoco model=\"armswing_human\">\n"
    << "  <!-- " << toString(sex) << ", height " << num(d.height_m) << " m, mass " << num(d.mass_kg)
    << " kg; de Leva 1996 segments. x forward, y left, z up. -->\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"0.001\" gravity=\"0 0 -9.81\" integrator=\"Euler\"/>\n"
    << "  <size njmax=\"500\" nconmax=\"100\" nstack=\"1000000\"/>\n"
    << "  <visual><headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.6 0.6 0.6\"/></visual>\n"
    << "  <default>\n"
    << "    <geom contype=\"2\" conaffinity=\"0\" condim=\"3\" friction=\"1 0.005 0.0001\""
    << " solref=\"0.004 1\" solimp=\"0.95 0.99 0.001\" rgba=\"0.8 0.65 0.55 1\"/>\n"
    << "    <joint damping=\"0\" armature=\"0\" stiffness=\"0\" frictionloss=\"0\"/>\n"
    << "    <motor gear=\"1\" ctrllimited=\"true\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light name=\"sun\" pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"50 50 0.1\" friction=\"1 0.005 0.0001\""
    << " contype=\"0\" conaffinity=\"2\" condim=\"3\" rgba=\"0.6 0.7 0.6 1\"/>\n"
    // A floor in three boxes (before, patch, after), for a stretch of other friction; parked far
    // below the plane until a world places them (and parks the plane instead).
    << "    <geom name=\"floor_before\" type=\"box\" size=\"1 50 0.05\" pos=\"0 0 -100\""
    << " contype=\"0\" conaffinity=\"2\" condim=\"3\" rgba=\"0.6 0.7 0.6 1\"/>\n"
    << "    <geom name=\"floor_patch\" type=\"box\" size=\"1 50 0.05\" pos=\"0 0 -100\""
    << " contype=\"0\" conaffinity=\"2\" condim=\"3\" rgba=\"0.75 0.6 0.45 1\"/>\n"
    << "    <geom name=\"floor_after\" type=\"box\" size=\"1 50 0.05\" pos=\"0 0 -100\""
    << " contype=\"0\" conaffinity=\"2\" condim=\"3\" rgba=\"0.6 0.7 0.6 1\"/>\n";
}

// The two segments of a limb (a leg or an arm), up to the distal segment's capsule: names, the
// proximal body's position in its parent, inertials, capsule radii and ends (m, body frames).
struct Limb {
  // Body names without the side suffix, and the proximal three-hinge joint's prefix ("hip").
  const char *proximal, *distal, *joint;
  // Proximal body position in its parent, as MJCF text.
  std::string pos;
  const Inertial &proximal_inertial, &distal_inertial;
  // Proximal capsule radius and length (the distal body sits at its end); distal radius and end z.
  double proximal_radius_m, proximal_length_m, distal_radius_m, distal_end_z_m;
  // The distal hinge's name prefix and its y axis (+1 knee, −1 elbow).
  const char* hinge;
  double hinge_axis_y;
};

// Opens a limb's proximal body (flexion, adduction and rotation hinges: −y, ∓x, ∓z) and its
// distal body (one hinge about ±y), each with its capsule; the distal body is left open.
void openLimb(std::ostream& x, const Limb& l, const std::vector<JointSpec>& joints, const std::string& sd,
              double side, const char* ind) {
  const auto J = [&](const std::string& name) -> const JointSpec& { return jointNamed(joints, name); };
  const std::string jn = l.joint;
  x << ind << "<body name=\"" << l.proximal << sd << "\" pos=\"" << l.pos << "\">\n"
    << ind << "  " << inertialXml(l.proximal_inertial) << "\n"
    << ind << "  " << hingeXml(J(jn + "_flex" + sd), 0, -1, 0) << "\n"
    << ind << "  " << hingeXml(J(jn + "_add" + sd), -side, 0, 0) << "\n"
    << ind << "  " << hingeXml(J(jn + "_rot" + sd), 0, 0, -side) << "\n"
    << ind << "  <geom name=\"" << l.proximal << sd << "_geom\" type=\"capsule\" size=\"" << num(l.proximal_radius_m)
    << "\" fromto=\"" << v3(0, 0, 0) << " " << v3(0, 0, -l.proximal_length_m) << "\"/>\n"
    << ind << "  <body name=\"" << l.distal << sd << "\" pos=\"" << v3(0, 0, -l.proximal_length_m) << "\">\n"
    << ind << "    " << inertialXml(l.distal_inertial) << "\n"
    << ind << "    " << hingeXml(J(l.hinge + sd), 0, l.hinge_axis_y, 0) << "\n"
    << ind << "    <geom name=\"" << l.distal << sd << "_geom\" type=\"capsule\" size=\"" << num(l.distal_radius_m)
    << "\" fromto=\"" << v3(0, 0, 0) << " " << v3(0, 0, l.distal_end_z_m) << "\"/>\n";
}

// One leg, a child of the pelvis: thigh, shank, foot with its sites; side = +1 left, -1 right.
void writeLeg(std::ostream& x, const BodyDims& d, const std::vector<JointSpec>& joints, const std::string& sd,
              double side, const char* ind) {
  const auto J = [&](const std::string& name) -> const JointSpec& { return jointNamed(joints, name); };
  const double L_sh = d.len_shank_m, L_foot = d.len_foot_m, h_ankle = d.ankle_height_m;
  openLimb(x,
           {"thigh", "shank", "hip", v3(0, side * d.hip_width_m / 2, 0), d.thigh, d.shank, d.r_thigh_m,
            d.len_thigh_m, d.r_shank_m, -(L_sh - d.r_shank_m), "knee", 1.0},
           joints, sd, side, ind);
  x << ind << "    <body name=\"foot" << sd << "\" pos=\"" << v3(0, 0, -L_sh) << "\">\n"
    << ind << "      " << inertialXml(d.foot) << "\n"
    << ind << "      " << hingeXml(J("ankle_flex" + sd), 0, -1, 0) << "\n"
    << ind << "      " << hingeXml(J("ankle_inv" + sd), -side, 0, 0) << "\n"
    << ind << "      <geom name=\"foot" << sd << "_geom\" type=\"box\" size=\""
    << v3(L_foot / 2, d.foot_width_m / 2, h_ankle / 2) << "\" pos=\""
    << v3((0.5 - kAnkleFromHeel) * L_foot, 0, -h_ankle / 2) << "\" rgba=\"0.3 0.3 0.35 1\"/>\n"
    << ind << "      <site name=\"sole" << sd << "\" pos=\"" << v3((0.5 - kAnkleFromHeel) * L_foot, 0, -h_ankle)
    << "\" size=\"0.01\"/>\n"
    << ind << "      <site name=\"heel" << sd << "\" pos=\"" << v3(-kAnkleFromHeel * L_foot, 0, -h_ankle)
    << "\" size=\"0.008\"/>\n"
    << ind << "      <site name=\"toe" << sd << "\" pos=\"" << v3((1.0 - kAnkleFromHeel) * L_foot, 0, -h_ankle)
    << "\" size=\"0.008\"/>\n"
    << ind << "    </body>\n"
    << ind << "  </body>\n"
    << ind << "</body>\n";
}

// One arm, a child of the torso: upper arm, forearm, hand (welded); side = +1 left, -1 right.
void writeArm(std::ostream& x, const BodyDims& d, const std::vector<JointSpec>& joints, const std::string& sd,
              double side, const char* ind) {
  const double L_fa = d.len_forearm_m, r_hand = d.r_hand_m;
  openLimb(x,
           {"upper_arm", "forearm", "shoulder", v3(0, side * d.shoulder_width_m / 2, d.z_supra_m - d.z_omph_m),
            d.upper_arm, d.forearm, d.r_upper_arm_m, d.len_upper_arm_m, d.r_forearm_m, -L_fa, "elbow", -1.0},
           joints, sd, side, ind);
  x << ind << "    <body name=\"hand" << sd << "\" pos=\"" << v3(0, 0, -L_fa) << "\">\n"
    << ind << "      " << inertialXml(d.hand) << "\n"
    << ind << "      <geom name=\"hand" << sd << "_geom\" type=\"capsule\" size=\"" << num(r_hand)
    << "\" fromto=\"" << v3(0, 0, -r_hand) << " " << v3(0, 0, -d.len_hand_m) << "\"/>\n"
    << ind << "    </body>\n"
    << ind << "  </body>\n"
    << ind << "</body>\n";
}

// The torso's opening (lumbar hinges, trunk and shoulder geoms) and the whole head; the torso
// body is left open for the arms.
void writeTorsoAndHead(std::ostream& x, const BodyDims& d, const std::vector<JointSpec>& joints) {
  const auto J = [&](const std::string& name) -> const JointSpec& { return jointNamed(joints, name); };
  const double z_supra = d.z_supra_m, z_omph = d.z_omph_m, r_torso = d.r_torso_m, r_shoulders = d.r_shoulders_m;
  const double sh_w = d.shoulder_width_m;
  x << "      <body name=\"torso\" pos=\"" << v3(0, 0, d.len_lower_trunk_m) << "\">\n"
    << "        " << inertialXml(d.torso) << "\n"
    << "        " << hingeXml(J("lumbar_flex"), 0, 1, 0) << "\n"
    << "        " << hingeXml(J("lumbar_bend"), -1, 0, 0) << "\n"
    << "        " << hingeXml(J("lumbar_rot"), 0, 0, 1) << "\n"
    << "        <geom name=\"torso_geom\" type=\"capsule\" size=\"" << num(r_torso) << "\" fromto=\""
    << v3(0, 0, r_torso * 0.5) << " " << v3(0, 0, z_supra - z_omph - r_torso * 0.5) << "\"/>\n"
    << "        <geom name=\"shoulders_geom\" type=\"capsule\" size=\"" << num(r_shoulders) << "\" fromto=\""
    << v3(0, sh_w / 2, z_supra - z_omph - r_shoulders) << " " << v3(0, -sh_w / 2, z_supra - z_omph - r_shoulders)
    << "\"/>\n"
    << "        <body name=\"head\" pos=\"" << v3(0, 0, d.z_neck_m - z_omph) << "\">\n"
    << "          " << inertialXml(d.head) << "\n"
    << "          " << hingeXml(J("neck_flex"), 0, 1, 0) << "\n"
    << "          " << hingeXml(J("neck_bend"), -1, 0, 0) << "\n"
    << "          " << hingeXml(J("neck_rot"), 0, 0, 1) << "\n"
    << "          <geom name=\"head_geom\" type=\"sphere\" size=\"" << num(d.r_head_m) << "\" pos=\""
    << v3(0, 0, d.head_top_m - d.r_head_m) << "\"/>\n"
    << "        </body>\n";
}

// The free-floating body tree: pelvis with both legs, torso with head and both arms.
void writeBodyTree(std::ostream& x, const BodyDims& d, const std::vector<JointSpec>& joints) {
  const double hip_w = d.hip_width_m, L_lt = d.len_lower_trunk_m;
  x << "    <body name=\"pelvis\" pos=\"" << v3(0, 0, d.z_hip_m) << "\">\n"
    << "      <freejoint name=\"root\"/>\n"
    << "      " << inertialXml(d.pelvis) << "\n"
    << "      <geom name=\"pelvis_geom\" type=\"capsule\" size=\"" << num(d.r_pelvis_m) << "\" fromto=\""
    << v3(0, hip_w / 2, L_lt * 0.4) << " " << v3(0, -hip_w / 2, L_lt * 0.4) << "\"/>\n";
  writeLeg(x, d, joints, "_l", +1, "      ");
  writeLeg(x, d, joints, "_r", -1, "      ");
  writeTorsoAndHead(x, d, joints);
  writeArm(x, d, joints, "_l", +1, "        ");
  writeArm(x, d, joints, "_r", -1, "        ");
  x << "      </body>\n"
    << "    </body>\n";
}

// The worldbody's close, one motor per joint (torque limits, N*m) and the document's close.
void writeActuatorsAndClose(std::ostream& x, const std::vector<JointSpec>& joints) {
  x << "  </worldbody>\n"
    << "  <actuator>\n";
  for (const auto& j : joints)
    x << "    <motor name=\"" << j.name << "\" joint=\"" << j.name << "\" ctrlrange=\""
      << num(-j.torque_limit_Nm) << " " << num(j.torque_limit_Nm) << "\"/>\n";
  x << "  </actuator>\n"
    << "</mujoco>\n";
}

}  // namespace

// "male" / "female".
std::string_view toString(Sex sex) { return sex == Sex::Male ? "male" : "female"; }

// "male" / "female" -> Sex; throws std::invalid_argument otherwise.
Sex sexFromString(std::string_view s) {
  if (s == "male") return Sex::Male;
  if (s == "female") return Sex::Female;
  throw std::invalid_argument("sex = '" + std::string(s) + "' must be 'male' or 'female'");
}

// Builds the MJCF and the numbers describing it.
HumanModel buildHumanModel(const BodyParams& body, const std::string& deleva_csv_path) {
  checkRange("height_m", body.height_m, 1.0, 2.5, "m");
  checkRange("mass_kg", body.mass_kg, 20.0, 200.0, "kg");
  const BodyDims d = bodyDims(body, deleva_csv_path);
  const double H = body.height_m, M = body.mass_kg;

  HumanModel hm;
  hm.joints = jointSpecs((M / kTorqueRefMass) * (H / kTorqueRefHeight));
  std::ostringstream x;
  writeHeaderAndFloor(x, body.sex, d);
  writeBodyTree(x, d, hm.joints);
  writeActuatorsAndClose(x, hm.joints);

  hm.mjcf = x.str();
  hm.total_mass_kg = d.pelvis.mass + d.torso.mass + d.head.mass +
                     2 * (d.upper_arm.mass + d.forearm.mass + d.hand.mass + d.thigh.mass + d.shank.mass +
                          d.foot.mass);
  hm.leg_length_m = d.len_thigh_m + d.len_shank_m;
  hm.ankle_height_m = d.ankle_height_m;
  hm.foot_length_m = d.len_foot_m;
  hm.foot_width_m = d.foot_width_m;
  hm.hip_width_m = d.hip_width_m;
  return hm;
}

}  // namespace armswing::model
