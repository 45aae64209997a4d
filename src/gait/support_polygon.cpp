#include "gait/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace armswing::gait {

namespace {

// z of (b − a) × (c − a): positive when a → b → c turns left.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a, v = c - a;
  return u.x() * v.y() - u.y() * v.x();
}

// Distance from p to the segment a–b, m.
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

}  // namespace

std::vector<Eigen::Vector2d> soleCorners(const Eigen::Vector2d& p_W_sole, const Eigen::Vector2d& heading,
                                         double length_m, double width_m) {
  const Eigen::Vector2d along = 0.5 * length_m * heading.normalized();
  const Eigen::Vector2d across = 0.5 * width_m * Eigen::Vector2d(-heading.y(), heading.x()).normalized();
  return {p_W_sole + along + across, p_W_sole + along - across, p_W_sole - along - across, p_W_sole - along + across};
}

double distanceOutsideHull(const Eigen::Vector2d& p_W, std::vector<Eigen::Vector2d> points) {
  if (points.empty()) throw std::logic_error("distanceOutsideHull: no points");
  // Andrew's monotone chain: the hull counter-clockwise, without collinear points.
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t h = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // lower chain
    while (h >= 2 && cross(hull[h - 2], hull[h - 1], points[i]) <= 0) --h;
    hull[h++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = h + 1; i-- > 0;) {  // upper chain
    while (h >= lower && cross(hull[h - 2], hull[h - 1], points[i]) <= 0) --h;
    hull[h++] = points[i];
  }
  hull.resize(h > 1 ? h - 1 : 1);
  if (hull.size() < 3) {  // a point or a segment
    return hull.size() == 1 ? (p_W - hull[0]).norm() : distanceToSegment(p_W, hull[0], hull[1]);
  }
  bool inside = true;
  double distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    if (cross(a, b, p_W) < 0) inside = false;
    distance = std::min(distance, distanceToSegment(p_W, a, b));
  }
  return inside ? 0.0 : distance;
}

}  // namespace armswing::gait
