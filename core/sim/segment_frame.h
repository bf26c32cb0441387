#pragma once
// The frame of a leg segment, shared by the engines' builds (ODE: simulator_build.cpp, MuJoCo:
// mujoco/mujoco_xml.cpp) so that both place the same boxes.
#include <Eigen/Geometry>

namespace gs::sim {

/// A frame whose x axis runs along `along` and whose y axis is `side` (made orthogonal).
inline Eigen::Matrix3d segmentFrame(const Eigen::Vector3d& along, const Eigen::Vector3d& side) {
    Eigen::Vector3d x = along.normalized();
    Eigen::Vector3d y = (side - side.dot(x) * x).normalized();
    Eigen::Matrix3d m;
    m.col(0) = x;
    m.col(1) = y;
    m.col(2) = x.cross(y);
    return m;
}

} // namespace gs::sim
