#include "gantry/model/inertia.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace gantry {

Vector3 principal_moments(const Matrix3& inertia) {
  return Eigen::SelfAdjointEigenSolver<Matrix3>(inertia, Eigen::EigenvaluesOnly).eigenvalues();
}

bool is_rigid_body_inertia(const Matrix3& inertia) {
  if (!inertia.allFinite() || (inertia - inertia.transpose()).norm() > 1e-12 * std::max(inertia.norm(), 1e-300))
    return false;
  const Vector3 m = principal_moments(inertia);
  const double slack = 1e-9 * std::max(inertia.trace(), 0.0);
  return m.x() >= -slack && m.x() <= m.y() + m.z() + slack && m.y() <= m.x() + m.z() + slack &&
         m.z() <= m.x() + m.y() + slack;
}

}  // namespace gantry
