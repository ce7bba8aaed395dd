#include "gantry/model/shape.hpp"

#include <numbers>

namespace gantry {

const char* to_string(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::point:
      return "point";
    case Shape::Kind::solid_cylinder:
      return "solid_cylinder";
    case Shape::Kind::ring:
      return "ring";
    case Shape::Kind::disc:
      return "disc";
    case Shape::Kind::box:
      return "box";
  }
  return "?";
}

double volume(const Shape& s) {
  constexpr double pi = std::numbers::pi;
  switch (s.kind) {
    case Shape::Kind::point:
      return 0;
    case Shape::Kind::solid_cylinder:
    case Shape::Kind::disc:
      return pi * s.radius * s.radius * s.length;
    case Shape::Kind::ring:
      return pi * (s.radius * s.radius - s.inner_radius * s.inner_radius) * s.length;
    case Shape::Kind::box:
      return s.size.x() * s.size.y() * s.size.z();
  }
  return 0;
}

Vector3 principal_inertia(const Shape& s, double m) {
  switch (s.kind) {
    case Shape::Kind::point:
      return Vector3::Zero();
    case Shape::Kind::solid_cylinder:
    case Shape::Kind::disc: {
      const double r2 = s.radius * s.radius;
      const double across = m * (3 * r2 + s.length * s.length) / 12;
      return {across, across, m * r2 / 2};
    }
    case Shape::Kind::ring: {
      const double r2 = s.radius * s.radius + s.inner_radius * s.inner_radius;
      const double across = m * (3 * r2 + s.length * s.length) / 12;
      return {across, across, m * r2 / 2};
    }
    case Shape::Kind::box: {
      const Vector3 e2 = s.size.cwiseProduct(s.size);
      return {m * (e2.y() + e2.z()) / 12, m * (e2.x() + e2.z()) / 12, m * (e2.x() + e2.y()) / 12};
    }
  }
  return Vector3::Zero();
}

}  // namespace gantry
