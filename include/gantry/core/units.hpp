// Quantities with units at the edges: "1200 mm", "150 m/min", "360 deg/s", "1.2 kg*m^2".
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace gantry {

// Exponents of length, mass, time, angle and electric current. Angle is kept as its own base so
// that "2 m/s" is refused where an angular speed is needed (SI makes the radian dimensionless).
struct Dimension {
  std::array<int, 5> e{};  // L, M, T, angle, I
  friend bool operator==(const Dimension&, const Dimension&) = default;
};

namespace dim {
inline constexpr Dimension none{{0, 0, 0, 0, 0}};
inline constexpr Dimension length{{1, 0, 0, 0, 0}};
inline constexpr Dimension mass{{0, 1, 0, 0, 0}};
inline constexpr Dimension time{{0, 0, 1, 0, 0}};
inline constexpr Dimension angle{{0, 0, 0, 1, 0}};
inline constexpr Dimension velocity{{1, 0, -1, 0, 0}};
inline constexpr Dimension acceleration{{1, 0, -2, 0, 0}};
inline constexpr Dimension jerk{{1, 0, -3, 0, 0}};
inline constexpr Dimension angular_velocity{{0, 0, -1, 1, 0}};
inline constexpr Dimension angular_acceleration{{0, 0, -2, 1, 0}};
inline constexpr Dimension force{{1, 1, -2, 0, 0}};
inline constexpr Dimension moment{{2, 1, -2, 0, 0}};
inline constexpr Dimension inertia{{2, 1, 0, 0, 0}};
inline constexpr Dimension density{{-3, 1, 0, 0, 0}};
inline constexpr Dimension frequency{{0, 0, -1, 0, 0}};
inline constexpr Dimension stiffness{{0, 1, -2, 0, 0}};  // N/m
inline constexpr Dimension current{{0, 0, 0, 0, 1}};
inline constexpr Dimension voltage{{2, 1, -3, 0, -1}};
inline constexpr Dimension capacitance{{-2, -1, 4, 0, 2}};  // F = A*s/V
inline constexpr Dimension resistance{{2, 1, -3, 0, -2}};   // ohm = V/A
inline constexpr Dimension power{{2, 1, -3, 0, 0}};
inline constexpr Dimension energy{{2, 1, -2, 0, 0}};              // J, the dimension of a moment
inline constexpr Dimension pressure{{-1, 1, -2, 0, 0}};           // Pa: a modulus
inline constexpr Dimension area_moment{{4, 0, 0, 0, 0}};          // m^4: a section's second moment of area
inline constexpr Dimension torsional_rigidity{{3, 1, -2, 0, 0}};  // N*m^2: G J
inline constexpr Dimension mass_per_length{{-1, 1, 0, 0, 0}};     // kg/m
}  // namespace dim

// "a length, like \"1200 mm\"": the name of a dimension with an example, for error messages.
std::string describe(const Dimension& d);

// The SI unit in which values of this dimension are kept, as messages print it: "kg", "m/s^2",
// "N*m"; the base units for an unnamed one ("m^2*kg*s^-3"); "" for a plain number.
std::string si_unit(const Dimension& d);

struct Quantity {
  double si = 0;  // value in SI units (angles in rad)
  Dimension dimension;
};

// Parses "<number> <unit expression>", the expression a product of symbols with integer powers
// ("kg*m^2", "m/s^2", "N*m", "deg/s"). Throws std::invalid_argument with a message that says
// what was wrong ("unknown unit 'mmm'", "no number").
Quantity parse_quantity(std::string_view text);

// The same with the dimension checked: throws std::invalid_argument("... expected <describe(d)>").
double parse_quantity_as(std::string_view text, const Dimension& expected);

}  // namespace gantry
