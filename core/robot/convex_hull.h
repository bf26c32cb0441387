#pragma once
// The convex hull of points in the plane (Andrew's monotone chain), counter-clockwise, without
// collinear points: the support polygon of the feet on the ground.
#include <Eigen/Core>

#include <vector>

namespace gs::robot {

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

} // namespace gs::robot
