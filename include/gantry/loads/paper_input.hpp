// The paper method's inputs read off a model at a state: the distances a..w from the model's
// coordinates (the coordinate model of docs/theory.md), masses and inertias by body role.
#pragma once

#include <string>
#include <vector>

#include "gantry/loads/paper_method.hpp"
#include "gantry/model/state.hpp"

namespace gantry {

struct PaperSetup {
  PaperInput input;
  int axis_X = -1, axis_Y = -1, axis_Z = -1, axis_C = -1;  // model axes of the paper's axes 1..4
  std::vector<std::string> notes;                          // what the paper's form could not represent (warnings)
};

// Needs bodies with the roles object, effector, orientation (and optionally flange), vertical,
// carriage and beam, each role on one axis, and the rollers T1..T12 for the pitches; throws
// InputError (at the model's file) naming what is missing.
PaperSetup paper_setup(const Model& model, const State& state);

}  // namespace gantry
