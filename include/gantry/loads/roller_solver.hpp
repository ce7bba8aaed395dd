// Minimum-norm roller reactions with cam followers that can only push.
#pragma once

#include "gantry/model/roller_system.hpp"

namespace gantry {

struct RollerSolution {
  RollerVector x;         // reactions, one per unknown of the system [N]
  bool balanced = true;   // false: no admissible reactions balance the load
  double unbalanced = 0;  // norm of A x - b left over (forces in N, moments divided by the layout's lever)
};

// Solves  min |x|^2  subject to  A x = b  and  x_i >= 0 for the unilateral unknowns.
// This is the complementary-energy statement of a rigid member on equal, unilateral springs: a
// roller carries k times its approach, or nothing where a gap opens. The dual variable is the
// member's small displacement u (6 components): x = max(0, A^T u) on unilateral unknowns and A^T u
// on the others; u is found by a semismooth Newton iteration on the concave dual with a line search
// (finite for this piecewise quadratic). When A x = b has no admissible solution (the member tips),
// returns the least-squares best and balanced = false.
// piece_hint (optional, in and out): the linear piece (RollerSystem::pieces) to try first, and on
// return the piece that solved it (-1 when none did): a warm start for a sequence of loads.
RollerSolution solve_roller_reactions(const RollerSystem& system, const Vector6& b, int* piece_hint = nullptr);

}  // namespace gantry
