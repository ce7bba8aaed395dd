// One full evaluation: kinematics, body loads, centre loads, distribution.
#pragma once

#include "gantry/loads/body_loads.hpp"
#include "gantry/loads/centre_loads.hpp"
#include "gantry/loads/distribution.hpp"
#include "gantry/loads/kinematics.hpp"

namespace gantry {

// Checks that the state fits the model (sizes, finite values) and runs the four steps.
// Throws PreconditionError on a state that does not fit.
void evaluate_loads(const Model& model, const State& state, Data& data);

}  // namespace gantry
