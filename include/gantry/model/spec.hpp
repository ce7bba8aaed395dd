// What a scenario says, before anything is derived from it (MuJoCo's spec to model): the axes,
// rollers, bodies and loads as read, each with its source position, in SI units with every name
// resolved to an index. io/ reads files into a Spec (read_scenario); compile makes the Model
// that the algorithms evaluate.
#pragma once

#include "gantry/core/diagnostics.hpp"
#include "gantry/model/model.hpp"

namespace gantry {

struct Spec : Description {};

// The Model of a spec: every check the algorithms rely on (PreconditionError for a spec built in
// code that breaks them, InputError at the axis' source for a roller layout that cannot carry a
// component of its guide load) and every derived member built. `diagnostics` collects what is
// questionable but accepted.
Model compile(const Spec& spec, Diagnostics& diagnostics);

}  // namespace gantry
