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

}  // namespace gantry
