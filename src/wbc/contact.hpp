// One rigid contact of a foot with the floor, as data (compare Pinocchio's rigid-constraint
// models): its type, the site it acts at, and which rows of the 6-D contact wrench it constrains.
// Rows are always [force (3, W); moments about the constrained axes (W)]:
//   Sole6  flat sole, 6 rows: f (W) and m (W) at the site;
//   Line5  heel or toe edge, 5 rows: f (W) and m about the site's x and z axes; rotation about
//          the site's y axis (the edge) stays free;
//   Point3 a point, 3 rows: f (W); every rotation stays free.
// World frame W, SI units; n = nv.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "robot/robot_view.hpp"

namespace armswing::wbc {

// Contact types; the value is the number of constrained rows (None: no contact).
enum class ContactType { None = 0, Point3 = 3, Line5 = 5, Sole6 = 6 };

// Rows a contact type constrains.
constexpr int contactRows(ContactType type) { return static_cast<int>(type); }

// One contact: its type and the site whose origin is the contact point and whose axes are the
// contact frame (Line5: the edge runs along the site's y axis).
struct Contact {
  ContactType type = ContactType::None;
  int site = -1;
};

// Two contacts are the same when their types match and, when in contact, their sites.
inline bool operator==(const Contact& a, const Contact& b) {
  return a.type == b.type && (a.type == ContactType::None || a.site == b.site);
}

// What each foot touches, [left, right].
using ContactSet = std::array<Contact, 2>;

// The contacts of a set in row order, a Sole6 first when there is one (it selects the contact
// space's fast path); foot_of_contact[i] is the foot (0 left, 1 right) of contact i. Throws
// std::logic_error for a set without contact.
std::vector<Contact> contactsInRowOrder(const ContactSet& set, std::array<int, 2>& foot_of_contact);

// Rows of a foot's 6-D wrench [f; m] (W): the vertical force f_z and the vertical moment m_z.
inline constexpr int kWrenchRowForceZ = 2, kWrenchRowMomentZ = 5;

// Largest number of rows a set of two contacts has.
inline constexpr int kMaxContactRows = 12;

// The contact's constraint Jacobian rows (rows(type)×n, W) and their bias J̇q̇ (rows(type)),
// written to J.topRows(rows) and bias.head(rows). Allocation-free. `J6` is 6×n scratch.
void contactJacobian(const robot::RobotView& robot, const Contact& contact, Eigen::Ref<Eigen::MatrixXd> J6,
                     Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> bias);

// Expands a contact's wrench rows λ (rows(type)) to the 6-D wrench [f; m] (W) at the point
// p_W_ref (m): the moment about the contact site plus the force's moment arm.
Eigen::Matrix<double, 6, 1> wrenchAt(const robot::RobotView& robot, const Contact& contact,
                                     const Eigen::Ref<const Eigen::VectorXd>& lambda, const Eigen::Vector3d& p_W_ref);

// Weights w (rows(type)) with m_z = w·λ, the vertical (W z) moment about the contact site; zero
// for a point contact, which carries no moment.
void momentZWeights(const robot::RobotView& robot, const Contact& contact, Eigen::Ref<Eigen::VectorXd> w);

}  // namespace armswing::wbc
