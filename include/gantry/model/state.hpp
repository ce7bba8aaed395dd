// The motion state at which the loads are evaluated.
#pragma once

#include <vector>

#include "gantry/model/model.hpp"

namespace gantry {

// Positions from the reference pose, velocities and accelerations of every axis, in chain order
// [m, m/s, m/s^2 for linear axes; rad, rad/s, rad/s^2 for rotary ones].
struct State {
  std::vector<double> q, v, a;
  bool payload = true;  // false: bodies marked payload are absent

  // all axes at the reference pose, at rest
  static State rest(const Model& model);
};

}  // namespace gantry
