// The last step of building a Model, whether from a file or in code: checks what the algorithms
// rely on and derives the roller equilibrium systems.
#pragma once

#include "gantry/model/model.hpp"

namespace gantry {

// Normalises directions, checks sizes, indices and finite positive values (PreconditionError),
// checks that each roller layout can carry every component of its guide load (InputError at the
// axis' source position, naming the component), and builds Axis::guide.
void finalize_model(Model& model);

// Whether the model's derived members match its description (finalize_model has run since the
// last change of its axes, rollers or bodies): what Data's constructor checks.
bool derived_fits(const Model& model);

}  // namespace gantry
