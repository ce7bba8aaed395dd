// Umbrella header: includes every public header of gantry-loads.
#pragma once

#include "gantry/cli/cli_state.hpp"
#include "gantry/cli/output.hpp"
#include "gantry/core/error.hpp"
#include "gantry/core/types.hpp"
#include "gantry/io/scenario.hpp"
#include "gantry/io/units.hpp"
#include "gantry/io/writer.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/loads/paper_input.hpp"
#include "gantry/loads/paper_method.hpp"
#include "gantry/loads/roller_solver.hpp"
#include "gantry/model/finalize.hpp"
#include "gantry/model/model.hpp"
#include "gantry/model/state.hpp"
