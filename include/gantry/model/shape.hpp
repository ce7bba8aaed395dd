// Solid shapes whose mass and inertia the user may give instead of numbers.
#pragma once

#include <string>

#include "gantry/core/types.hpp"

namespace gantry {

// A homogeneous solid with its symmetry axis along the world Z axis at the reference pose.
// Lengths in m; the inertia it yields is about its mass centre, along X, Y, Z.
struct Shape {
  enum class Kind { point, solid_cylinder, ring, disc, box };
  Kind kind = Kind::point;
  double radius = 0;               // solid cylinder, disc; outer radius of a ring [m]
  double inner_radius = 0;         // ring [m]
  double length = 0;               // cylinder and ring along Z; disc thickness [m]
  Vector3 size = Vector3::Zero();  // box edges along X, Y, Z [m]
};

const char* to_string(Shape::Kind kind);

// Volume of the shape [m^3] (0 for a point).
double volume(const Shape& shape);

// Principal inertia about the mass centre along X, Y, Z for the given mass [kg*m^2].
// Solid cylinder: Izz = m R^2/2, Ixx = Iyy = m (3R^2 + L^2)/12; ring (thick-walled tube):
// Izz = m (R^2 + Ri^2)/2, Ixx = m (3(R^2 + Ri^2) + L^2)/12; disc = cylinder of its thickness;
// box: m (b^2 + c^2)/12 about each edge direction (any textbook table of mass moments of inertia).
Vector3 principal_inertia(const Shape& shape, double mass);

}  // namespace gantry
