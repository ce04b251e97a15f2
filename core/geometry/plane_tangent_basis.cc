#include "core/geometry/plane_tangent_basis.h"

#include <Eigen/Geometry>
#include <cmath>

namespace wbp {

void PlaneTangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d axis = std::abs(n.x()) > std::cos(25.0 * M_PI / 180.0)
                                   ? Eigen::Vector3d::UnitY()
                                   : Eigen::Vector3d::UnitX();
  t1 = (axis - axis.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

}  // namespace wbp
