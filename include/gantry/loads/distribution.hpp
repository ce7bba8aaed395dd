// Distribution of each centre's load onto the drive and the guide rollers (paper step 6,
// section 3.4, corrected: see docs/theory.md).
#pragma once

#include "gantry/loads/data.hpp"

namespace gantry {

// The drive takes the component along a linear axis (the torque about a rotary one) at its line
// of action; the rollers share the rest as a rigid member on equal-stiffness rollers (the
// minimum-norm reactions, cam followers pushing only); friction is mu times the sum of the radial
// loads. Needs reduce_loads_to_centres; writes the rest of data.axis.
void distribute_loads(const Model& model, Data& data);

// The first half of distribute_loads for axis k: writes drive, per_drive_N, per_drive and guide_load_W, and
// returns the right-hand side b = -[guide force; guide moment] of the roller equations A x = b, in
// the carrier frame at the centre (unscaled, N and N*m). Needs reduce_loads_to_centres.
Vector6 split_drive_load(const Model& model, Data& data, int k);

// The second half: the roller reactions of axis k for that right-hand side, into data.axis[k]
// (rollers, balanced, unbalanced, friction_N).
void distribute_guide_load(const Model& model, Data& data, int k, const Vector6& b);

}  // namespace gantry
