// JSON pieces shared by the outputs (private to src/cli).
#pragma once

#include <nlohmann/json.hpp>

#include "gantry/model/model.hpp"
#include "gantry/model/state.hpp"

namespace gantry {

// CONF of the envelope's JSON: {"at": {...}, "accel": {...}, "vel": {...}, "payload": bool}, SI
nlohmann::json configuration_json(const Model& model, const State& state);

}  // namespace gantry
