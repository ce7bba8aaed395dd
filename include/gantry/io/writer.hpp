// Writes a Model back as a scenario file in the general form, exact to the last bit (every value
// in SI units with the shortest representation that reads back identically).
#pragma once

#include <string>

#include "gantry/model/model.hpp"

namespace gantry {

std::string general_form_toml(const Model& model);

}  // namespace gantry
