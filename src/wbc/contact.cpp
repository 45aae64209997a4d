#include "wbc/contact.hpp"

#include <stdexcept>

namespace armswing::wbc {

std::vector<Contact> contactsInRowOrder(const ContactSet& set, std::array<int, 2>& foot_of_contact) {
  std::vector<Contact> out;
  const bool right_first = set[1].type == ContactType::Sole6 && set[0].type != ContactType::Sole6;
  for (int i = 0; i < 2; ++i) {
    const int foot = right_first ? 1 - i : i;
    if (set[foot].type == ContactType::None) continue;
    foot_of_contact[out.size()] = foot;
    out.push_back(set[foot]);
  }
  if (out.empty()) throw std::logic_error("wbc: a contact set without contact");
  return out;
}

void contactJacobian(const robot::RobotView& robot, const Contact& contact, Eigen::Ref<Eigen::MatrixXd> J6,
                     Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> bias) {
  if (contact.type == ContactType::Sole6) {
    robot.siteJacobian(contact.site, J.topRows<6>());
    bias.head<6>() = robot.siteBiasAcceleration(contact.site);
    return;
  }
  robot.siteJacobian(contact.site, J6);
  const Eigen::Matrix<double, 6, 1> a = robot.siteBiasAcceleration(contact.site);
  J.topRows<3>() = J6.topRows<3>();
  bias.head<3>() = a.head<3>();
  if (contact.type == ContactType::Line5) {
    // ω·u = 0 for the site's x and z axes u; u is fixed in the foot, so d/dt(u·ω) = u·ω̇.
    const Eigen::Matrix3d R = robot.R_W_site(contact.site);
    J.row(3).noalias() = R.col(0).transpose() * J6.bottomRows<3>();
    J.row(4).noalias() = R.col(2).transpose() * J6.bottomRows<3>();
    bias[3] = R.col(0).dot(a.tail<3>());
    bias[4] = R.col(2).dot(a.tail<3>());
  }
}

Eigen::Matrix<double, 6, 1> wrenchAt(const robot::RobotView& robot, const Contact& contact,
                                     const Eigen::Ref<const Eigen::VectorXd>& lambda, const Eigen::Vector3d& p_W_ref) {
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  if (contact.type == ContactType::None) return out;
  out.head<3>() = lambda.head<3>();
  if (contact.type == ContactType::Sole6) {
    out.tail<3>() = lambda.segment<3>(3);
  } else if (contact.type == ContactType::Line5) {
    const Eigen::Matrix3d R = robot.R_W_site(contact.site);
    out.tail<3>() = R.col(0) * lambda[3] + R.col(2) * lambda[4];
  }
  out.tail<3>() += (robot.p_W_site(contact.site) - p_W_ref).cross(out.head<3>());
  return out;
}

void momentZWeights(const robot::RobotView& robot, const Contact& contact, Eigen::Ref<Eigen::VectorXd> w) {
  w.setZero();
  if (contact.type == ContactType::Sole6) {
    w[kWrenchRowMomentZ] = 1.0;
  } else if (contact.type == ContactType::Line5) {
    const Eigen::Matrix3d R = robot.R_W_site(contact.site);
    w[3] = R(2, 0);
    w[4] = R(2, 2);
  }
}

}  // namespace armswing::wbc
