// Presentation of a sizing: a readable table of the verdicts, or JSON with stable keys (a
// contract: scenario, verdict, axes.<axis>.{verdict, governing, components[{kind, id, checks[{check,
// value, limit, unit, margin, pass, case}]}]}, candidates.<axis>[{rank, motor, gearbox, pinion,
// margin}]), SI units as the unit keys say.
#pragma once

#include <string>

#include "gantry/present/output.hpp"
#include "gantry/sizing/size_robot.hpp"

namespace gantry {

// table or json (csv is not offered for a nested report)
std::string format_sizing(const Model& model, const RobotSizing& sizing, Format format);

}  // namespace gantry
