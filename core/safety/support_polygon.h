#pragma once
// Static stability: the centre of mass projected on the floor against the support polygon of
// the feet on the ground. The margin is the distance from the projection to the nearest edge
// of the polygon, positive inside and negative outside (or with fewer than three feet down).
#include "robot/convex_hull.h"
#include "sim/simulator.h"

#include <Eigen/Core>
#include <vector>

namespace gs::safety {

using robot::convexHull;

/// Signed distance of `point` to the polygon spanned by `feet` (any order): inside positive.
/// One or two feet: minus the distance to that point or segment. No feet: -infinity.
double stabilityMargin(const Eigen::Vector2d& point, const std::vector<Eigen::Vector2d>& feet);

/// The whole robot's centre of mass in the world frame, from the bodies of the simulator.
Eigen::Vector3d centreOfMass(const sim::Simulator& sim);

/// The margin now: feet within `groundClearance_m` of the floor support.
double stabilityMarginNow(const sim::Simulator& sim, double groundClearance_m);

} // namespace gs::safety
