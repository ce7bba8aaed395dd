// Whether a 3x3 inertia tensor is a rigid body's: symmetric, its principal moments >= 0 and each
// at most the sum of the other two (the triangle inequality of I = sum m (|r|^2 1 - r r^T); equality
// for a flat body). The scenario's `inertia_products` and the URDF import check with it.
#pragma once

#include "gantry/core/types.hpp"

namespace gantry {

// the principal moments of a symmetric tensor, ascending [kg*m^2]
Vector3 principal_moments(const Matrix3& inertia);

// true when the principal moments are >= 0 and each at most the sum of the other two, both
// within a slack of 1e-9 of the tensor's trace
bool is_rigid_body_inertia(const Matrix3& inertia);

}  // namespace gantry
