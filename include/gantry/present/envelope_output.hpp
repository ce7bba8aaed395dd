// Presentation of a load envelope: a table with units, JSON (SI units, stable keys), CSV.
#pragma once

#include <string>

#include "gantry/loads/envelope.hpp"
#include "gantry/present/output.hpp"
#include "gantry/structure/deflection.hpp"

namespace gantry {

// The options of `gantry loads` that reproduce a configuration, e.g.
// "--at X=0m,Y=-3.2m,Z=0m,C=0rad --accel X=4m/s^2,Y=-4m/s^2,Z=0m/s^2,C=0rad/s^2 --vel C=0rad/s --payload on".
std::string loads_arguments(const Model& model, const State& state);

// A word for the shell: as it is where it holds only the usual file-name characters, else quoted.
std::string shell_word(const std::string& word);

// A ready `gantry loads` command for a configuration: "gantry loads <scenario> --at ...", the
// scenario's path as given (quoted for the shell where needed), none for the embedded reference.
std::string loads_command(const Model& model, const State& state, const std::string& scenario);

// " --bounds Object.mass=high,...": the ranges' values for gantry loads; "" for a model without
// ranges (or bounds of another count)
std::string bounds_arguments(const Model& model, const std::vector<Bound>& bounds);

// The envelope as a table, JSON or CSV. `max` and `min` are the proven bounds (Extreme::bound),
// the attained values and their configurations beside them; `scenario` (the file's path, empty
// for the embedded reference) goes into the ready commands.
// With `structure` (worst_deflection of a model with [axis.structure]), JSON gains `structure
// {deflection.{total, <axis>}.{max_mm, at, command}, frequency.<axis>.{min_Hz, at, command}, states,
// exact}` and the table its lines; the CSV is the quantities' only.
std::string format_envelope(const Model& model, const Envelope& envelope, Format format,
                            const std::string& scenario = {}, const WorstDeflection* structure = nullptr);

}  // namespace gantry
