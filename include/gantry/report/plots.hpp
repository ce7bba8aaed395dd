// Charts of the report, drawn by PLplot (Debian libplplot-dev) with its SVG device and returned as
// SVG text to embed in the page (no network, no script).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gantry {

struct Series {
  std::string name;
  std::vector<double> y;
};

// A unit with the SI prefix that brings `largest` (in the unit) to 1 .. 999 of it: forces and
// torques only ("N" -> "kN" with factor 1e3, "N*m" -> "kN*m"); other units unchanged, factor 1.
// Charts divide their values by the factor and label the axis with the prefixed unit.
struct ScaledUnit {
  double factor = 1;
  std::string unit;
};
ScaledUnit si_scaled(double largest, const std::string& unit);

// y(x) of each series (y in the unit `y_label`, shown with its SI prefix), one colour each, with a legend.
std::string line_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<Series>& series);

// A motor's operating points over its torque-speed curves: the curves as lines of torque over
// speed (curve_speed, one Series per curve), the points (speed[i], torque[i]) as dots, at most
// `max_points` of them (every n-th sample). Speeds in rpm, torques in N*m (shown with its SI
// prefix), both taken as magnitudes (the first quadrant, as datasheets draw it).
std::string operating_points_svg(const std::string& title, const std::vector<double>& curve_speed,
                                 const std::vector<Series>& curves, const std::vector<double>& speed,
                                 const std::vector<double>& torque, size_t max_points = 400);

// One horizontal bar per quantity from its minimum to its maximum, zero marked (values in `unit`,
// shown with its SI prefix).
std::string range_chart_svg(const std::string& title, const std::string& unit, const std::vector<std::string>& names,
                            const std::vector<double>& min, const std::vector<double>& max);

// A value per cell of a grid (values[j][i] at x[i], y[j]), each cell coloured from red (the least)
// to green (the largest) and labelled with its value; a cell without one grey.
std::string grid_chart_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<std::vector<std::optional<double>>>& values);

}  // namespace gantry
