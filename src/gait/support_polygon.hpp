// The support polygon of a stance: the convex hull of the soles on the ground, in the horizontal
// plane of W (x forward, y left), m. Pure Eigen; used to judge whether a planned centre of
// pressure can be carried by the feet.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace armswing::gait {

// The four corners (W xy, m) of a rectangular sole centred at p_W_sole with its length along
// the unit heading (W xy), of the given length and width (m): the front two first (left of the
// heading, then right), then the rear two (right, then left).
std::vector<Eigen::Vector2d> soleCorners(const Eigen::Vector2d& p_W_sole, const Eigen::Vector2d& heading,
                                         double length_m, double width_m);

// How far (m) the point p_W lies outside the convex hull of `points` (W xy); 0 on or inside it.
// Needs at least one point.
double distanceOutsideHull(const Eigen::Vector2d& p_W, std::vector<Eigen::Vector2d> points);

}  // namespace armswing::gait
