// The equilibrium equations of one axis' rollers, built once per model.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gantry {

using Vector6 = Eigen::Matrix<double, 6, 1>;
constexpr int kMaxRollersPerAxis = 16;
constexpr int kMaxRollerUnknowns = 2 * kMaxRollersPerAxis;
using RollerMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRollerUnknowns>;
using RollerPinv = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxRollerUnknowns, 6>;
using RollerVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRollerUnknowns, 1>;

// Unknowns x (one radial per roller, one axial per roller that has one) and the 6 x n matrix A
// whose columns are the unit wrenches [n; p x n] at the calculus centre, in the carrier frame, so
// that equilibrium of the moving element is A x = -(guide load).
struct RollerSystem {
  RollerMatrix A;
  RollerPinv A_pinv;             // minimum-norm solution operator (bilateral relaxation)
  std::vector<int> roller;       // roller index of each unknown
  std::vector<bool> is_axial;    // unknown is the roller's axial load
  std::vector<bool> unilateral;  // unknown must be >= 0 (a cam follower's radial load)
  bool any_unilateral = false;
  double length_scale = 1;  // typical lever of the layout [m], balances forces and moments
};

}  // namespace gantry
