#pragma once
// Small fixed-size algebra for the kernels: Eigen's 3-vectors, nothing more.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gfem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace gfem
