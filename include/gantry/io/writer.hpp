// Writes a Model back as a scenario file in the general form, each value in a display unit (mm,
// deg, kg, m/s, N*m, ...) as the shortest plain decimal that reads back within 1e-9 of it
// (relative to the value, or to its vector's length): "200 mm", not "0.19999999999999998 m".
// Read back, the file gives the same loads to 1e-9.
#pragma once

#include <string>
#include <string_view>

#include "gantry/model/model.hpp"

namespace gantry {

// the relative tolerance of every value written
constexpr double kWrittenTolerance = 1e-9;

std::string general_form_toml(const Model& model);

// Single values as general_form_toml writes them, for the other writers of scenario files (the
// URDF import): the quoted shortest decimal in a display unit, `unit` one of "mm", "deg", "kg",
// "s", "kg*m^2", "m/s", "deg/s", "m/s^2", "deg/s^2", "N", "N*m" (PreconditionError otherwise),
// within kWrittenTolerance of `reference` where given; a vector's components within it of its
// length (or of `reference`); a unit direction's of 1.
std::string written_quantity(double value, std::string_view unit, double reference = 0);
std::string written_vector(const Vector3& v, std::string_view unit, double reference = -1);
std::string written_direction(const Vector3& v);
// a TOML basic string: "name", with quotes, backslashes and control characters escaped
std::string written_string(std::string_view text);

}  // namespace gantry
