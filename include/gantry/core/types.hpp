// Value types shared by every algorithm: vectors, rotations and wrenches, all in SI units.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gantry {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// A force and a moment reduced to one point; which point is carried by the name of the variable
// (F_O1_W: at O1, expressed in world axes).  [N, N*m]
struct Wrench {
  Vector3 force = Vector3::Zero();
  Vector3 moment = Vector3::Zero();

  Wrench& operator+=(const Wrench& other) {
    force += other.force;
    moment += other.moment;
    return *this;
  }
};

inline Wrench operator+(Wrench a, const Wrench& b) { return a += b; }

// The same wrench reduced to another point: p_AB is the position of the new point B relative to
// the old point A.  M_B = M_A + (A - B) x F = M_A - p_AB x F.
inline Wrench shifted(const Wrench& w_A, const Vector3& p_AB) {
  return {w_A.force, w_A.moment - p_AB.cross(w_A.force)};
}

// The wrench of a force F applied at point p, reduced to the world origin.
inline Wrench wrench_of_force_at(const Vector3& force, const Vector3& p) { return {force, p.cross(force)}; }

// A rigid transform x -> R x + p: the pose of a link frame in the world.
struct Pose {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();

  Vector3 operator*(const Vector3& x) const { return R * x + p; }
};

inline Pose compose(const Pose& a, const Pose& b) { return {a.R * b.R, a.R * b.p + a.p}; }

}  // namespace gantry
