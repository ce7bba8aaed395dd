#include "gantry/core/units.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gantry/core/number_chars.hpp"

namespace gantry {
namespace {

struct UnitSymbol {
  std::string_view symbol;
  double factor;  // to SI
  Dimension dimension;
};

constexpr double pi = std::numbers::pi;
constexpr int kMaxPower = 9;

// the symbols a gantry designer writes; prefixed forms are listed, not derived, to keep
// "mm" and "Mm" from surprising anyone
constexpr UnitSymbol kUnits[] = {
    {"m", 1, dim::length},
    {"mm", 1e-3, dim::length},
    {"cm", 1e-2, dim::length},
    {"dm", 1e-1, dim::length},
    {"km", 1e3, dim::length},
    {"um", 1e-6, dim::length},
    {"µm", 1e-6, dim::length},
    {"in", 0.0254, dim::length},
    {"ft", 0.3048, dim::length},
    {"kg", 1, dim::mass},
    {"g", 1e-3, dim::mass},
    {"t", 1e3, dim::mass},
    {"s", 1, dim::time},
    {"ms", 1e-3, dim::time},
    {"min", 60, dim::time},
    {"h", 3600, dim::time},
    {"rad", 1, dim::angle},
    {"mrad", 1e-3, dim::angle},
    {"deg", pi / 180, dim::angle},
    {"°", pi / 180, dim::angle},
    {"arcmin", pi / 10800, dim::angle},  // gearbox backlash as the makers print it
    {"rev", 2 * pi, dim::angle},
    {"rpm", 2 * pi / 60, dim::angular_velocity},
    {"N", 1, dim::force},
    {"kN", 1e3, dim::force},
    {"mN", 1e-3, dim::force},
    {"Nm", 1, dim::moment},  // N*m as the JSON keys spell it (moment_Nm)
    {"kNm", 1e3, dim::moment},
    {"Hz", 1, dim::frequency},
    {"kHz", 1e3, dim::frequency},
    {"A", 1, dim::current},
    {"mA", 1e-3, dim::current},
    {"W", 1, dim::power},
    {"kW", 1e3, dim::power},
    {"V", 1, dim::voltage},
    {"J", 1, dim::energy},
    {"kJ", 1e3, dim::energy},
    {"F", 1, dim::capacitance},
    {"mF", 1e-3, dim::capacitance},
    {"uF", 1e-6, dim::capacitance},
    {"µF", 1e-6, dim::capacitance},
    {"ohm", 1, dim::resistance},
    {"Pa", 1, dim::pressure},
    {"MPa", 1e6, dim::pressure},
    {"GPa", 1e9, dim::pressure},
};

Dimension times(Dimension a, const Dimension& b, int power) {
  for (size_t i = 0; i < a.e.size(); ++i) a.e[i] += power * b.e[i];
  return a;
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// one factor: symbol [^ [-]int]
void apply_factor(std::string_view factor, int sign, Quantity& q, std::string_view whole) {
  factor = trim(factor);
  int power = 1;
  if (const auto caret = factor.find('^'); caret != std::string_view::npos) {
    const std::string_view p = trim(factor.substr(caret + 1));
    const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), power);
    if (ec != std::errc{} || ptr != p.data() + p.size() || p.empty())
      throw std::invalid_argument(fmt::format("bad power '{}' in \"{}\"", p, whole));
    // no unit of mechanics needs more; a bound also keeps the exponent sums from overflowing
    if (power < -kMaxPower || power > kMaxPower)
      throw std::invalid_argument(fmt::format("power '{}' out of range in \"{}\"", p, whole));
    factor = trim(factor.substr(0, caret));
  } else if (factor.ends_with("²")) {
    power = 2, factor.remove_suffix(std::string_view("²").size());
  } else if (factor.ends_with("³")) {
    power = 3, factor.remove_suffix(std::string_view("³").size());
  } else if (const size_t digits = factor.find_last_not_of("0123456789");
             digits != std::string_view::npos && digits + 1 < factor.size()) {
    // "m/s2", "kg*m2": the power written without its caret, as plain-text tables print it
    const std::string_view p = factor.substr(digits + 1);
    std::from_chars(p.data(), p.data() + p.size(), power);
    if (p.size() > 1 || power > kMaxPower)
      throw std::invalid_argument(fmt::format("power '{}' out of range in \"{}\"", p, whole));
    factor = factor.substr(0, digits + 1);
  }
  if (factor.empty()) throw std::invalid_argument(fmt::format("missing unit symbol in \"{}\"", whole));
  for (const UnitSymbol& u : kUnits)
    if (u.symbol == factor) {
      q.si *= std::pow(u.factor, sign * power);
      q.dimension = times(q.dimension, u.dimension, sign * power);
      return;
    }
  if (factor.find(' ') != std::string_view::npos)
    throw std::invalid_argument(
        fmt::format("unknown unit '{}' in \"{}\" (units are joined by '*' or '/', like \"kg*m^2\")", factor, whole));
  throw std::invalid_argument(fmt::format("unknown unit '{}' in \"{}\"", factor, whole));
}

struct NamedDimension {
  Dimension d;
  const char* name;
  const char* example;
  const char* si;  // its SI unit, as the messages print it
};

const NamedDimension* named_dimension(const Dimension& d) {
  static const NamedDimension names[] = {
      {dim::none, "a plain number", "0.5", ""},
      {dim::length, "a length", "1200 mm", "m"},
      {dim::mass, "a mass", "80 kg", "kg"},
      {dim::time, "a time", "0.3 s", "s"},
      {dim::angle, "an angle", "90 deg", "rad"},
      {dim::velocity, "a speed", "150 m/min", "m/s"},
      {dim::acceleration, "an acceleration", "2.5 m/s^2", "m/s^2"},
      {dim::jerk, "a jerk", "50 m/s^3", "m/s^3"},
      {dim::angular_velocity, "an angular speed", "360 deg/s", "rad/s"},
      {dim::angular_acceleration, "an angular acceleration", "20 rad/s^2", "rad/s^2"},
      {dim::force, "a force", "500 N", "N"},
      {dim::moment, "a moment", "12 N*m", "N*m"},
      {dim::inertia, "a moment of inertia", "1.2 kg*m^2", "kg*m^2"},
      {dim::density, "a density", "7850 kg/m^3", "kg/m^3"},
      {dim::frequency, "a frequency", "1 kHz", "Hz"},
      {dim::stiffness, "a stiffness", "50 N/um", "N/m"},
      {dim::current, "a current", "12 A", "A"},
      {dim::voltage, "a voltage", "560 V", "V"},
      {dim::capacitance, "a capacitance", "470 uF", "F"},
      {dim::power, "a power", "500 W", "W"},
      {dim::resistance, "a resistance", "1.2 ohm", "ohm"},
      {dim::pressure, "a modulus", "210 GPa", "Pa"},
      {dim::area_moment, "a second moment of area", "1.2e6 mm^4", "m^4"},
      {dim::torsional_rigidity, "a torsional rigidity", "2e4 N*m^2", "N*m^2"},
      {dim::mass_per_length, "a mass per length", "12 kg/m", "kg/m"},
  };
  for (const NamedDimension& n : names)
    if (n.d == d) return &n;
  return nullptr;
}

// "m^2*kg*s^-3": the product of the base units
std::string base_units(const Dimension& d) {
  static const char* base[] = {"m", "kg", "s", "rad", "A"};
  std::string s;
  for (size_t i = 0; i < d.e.size(); ++i)
    if (d.e[i] != 0)
      s += fmt::format("{}{}{}", s.empty() ? "" : "*", base[i], d.e[i] == 1 ? "" : fmt::format("^{}", d.e[i]));
  return s;
}

}  // namespace

std::string describe(const Dimension& d) {
  if (const NamedDimension* n = named_dimension(d)) {
    if (d == dim::none) return n->name;
    return fmt::format("{}, like \"{}\"", n->name, n->example);
  }
  return fmt::format("a quantity in {}", base_units(d));
}

std::string si_unit(const Dimension& d) {
  if (const NamedDimension* n = named_dimension(d)) return n->si;
  return base_units(d);
}

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  double value = 0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (!s.empty() && s.front() == '+') ++begin;
  const auto [ptr, ec] = double_from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range)
    throw std::invalid_argument(
        fmt::format("the number in \"{}\" is out of range, expected a finite value of reasonable size", text));
  if (ec != std::errc{} || ptr == begin)
    throw std::invalid_argument(fmt::format("\"{}\" does not start with a number", text));
  if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("\"{}\" is not a finite number", text));
  Quantity q{value, dim::none};
  std::string_view rest = trim(std::string_view(ptr, static_cast<size_t>(end - ptr)));
  if (rest.empty()) return q;
  // split at '*', '/', and the middle dot, each operator applying to the next factor
  int sign = 1;
  size_t start = 0;
  for (size_t i = 0; i <= rest.size(); ++i) {
    const bool at_end = i == rest.size();
    const bool dot = !at_end && rest.substr(i).starts_with("·");
    if (at_end || rest[i] == '*' || rest[i] == '/' || dot) {
      apply_factor(rest.substr(start, i - start), sign, q, text);
      if (at_end) break;
      sign = rest[i] == '/' ? -1 : 1;
      start = i + (dot ? std::string_view("·").size() : 1);
      if (dot) i = start - 1;
    }
  }
  // a finite number can overflow in its conversion to SI ("1e308 km")
  if (!std::isfinite(q.si))
    throw std::invalid_argument(
        fmt::format("the number in \"{}\" is out of range, expected a finite value of reasonable size", text));
  return q;
}

double parse_quantity_as(std::string_view text, const Dimension& expected) {
  const Quantity q = parse_quantity(text);
  if (!(q.dimension == expected)) {
    std::string got = describe(q.dimension);
    if (const auto comma = got.find(','); comma != std::string::npos) got.resize(comma);
    throw std::invalid_argument(fmt::format("\"{}\" is {}, expected {}", text, got, describe(expected)));
  }
  return q.si;
}

}  // namespace gantry
