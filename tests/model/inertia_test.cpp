#include "gantry/model/inertia.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace gantry {
namespace {

Matrix3 tensor(double xx, double yy, double zz, double xy, double xz, double yz) {
  Matrix3 I;
  I << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return I;
}

// a box's principal moments turned by any rotation stay a rigid body's, with the same moments
TEST(Inertia, TurnedBoxKeepsItsPrincipalMoments) {
  const Vector3 d = 10.0 / 12 * Vector3(0.2 * 0.2 + 0.3 * 0.3, 0.1 * 0.1 + 0.3 * 0.3, 0.1 * 0.1 + 0.2 * 0.2);
  const Matrix3 R = Eigen::AngleAxisd(0.7, Vector3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Matrix3 I = R * d.asDiagonal() * R.transpose();
  EXPECT_TRUE(is_rigid_body_inertia(I));
  const Vector3 m = principal_moments(I);
  Vector3 sorted = d;
  std::sort(sorted.data(), sorted.data() + 3);
  EXPECT_LT((m - sorted).norm(), 1e-14);
}

TEST(Inertia, FlatBodyAndPointAreRigid) {
  EXPECT_TRUE(is_rigid_body_inertia(tensor(1, 1, 2, 0, 0, 0)));  // a flat disc: Izz = Ixx + Iyy
  EXPECT_TRUE(is_rigid_body_inertia(Matrix3::Zero()));
}

TEST(Inertia, ImpossibleTensorsAreRefused) {
  EXPECT_FALSE(is_rigid_body_inertia(tensor(1, 1, 2, 1.5, 0, 0)));  // a negative principal moment
  EXPECT_FALSE(is_rigid_body_inertia(tensor(1, 1, 5, 0, 0, 0)));    // Izz > Ixx + Iyy
  EXPECT_FALSE(is_rigid_body_inertia(tensor(-1, 1, 1, 0, 0, 0)));
  Matrix3 asymmetric = tensor(1, 1, 1, 0.1, 0, 0);
  asymmetric(1, 0) = 0;
  EXPECT_FALSE(is_rigid_body_inertia(asymmetric));
  EXPECT_FALSE(is_rigid_body_inertia(tensor(1, 1, std::nan(""), 0, 0, 0)));
}

}  // namespace
}  // namespace gantry
