// The members' deflection at the tool point and their first frequency (issue 19) against the
// Euler-Bernoulli closed forms: a cantilever Z column with its tip load F L^3 / 3EI, a simply
// supported span with its carriage in the middle F L^3 / 48EI, a tip mass on a cantilever
// sqrt(3EI / ((M + 33/140 m L) L^3)) / 2 pi; the twist G J; the settling time of vibration.hpp.
#include "gantry/structure/deflection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "gantry/io/scenario.hpp"
#include "gantry/loads/evaluate.hpp"

namespace gantry {
namespace {

constexpr double kE = 210e9, kI = 4e-7, kMpl = 5, kMass = 20, kG = 9.81;

// X carries a Z column sliding through its rollers, a gripper at its lower end 600 mm below O2
std::string column(const std::string& extra = "") {
  return R"(name = "column"
[[axis]]
name = "X"
direction = [1, 0, 0]
range = ["0 mm", "2000 mm"]
v_max = "2 m/s"
a_max = "5 m/s^2"
[[axis]]
name = "Z"
direction = [0, 0, 1]
range = ["0 mm", "400 mm"]
v_max = "1 m/s"
a_max = "5 m/s^2"
centre_moves = false
[axis.structure]
support = "cantilever"
E = "210 GPa"
I_bending = ["4e5 mm^4", "2e5 mm^4"]
G_J = "6.5e4 N*m^2"
mass_per_length = "5 kg/m"
[[body]]
name = "carriage"
axis = "X"
mass = "30 kg"
com = ["0 mm", "0 mm", "0 mm"]
[[body]]
name = "gripper"
axis = "Z"
mass = "20 kg"
com = ["0 mm", "0 mm", "-600 mm"]
payload = true
)" + extra;
}

State at(const Model& m, double x, double z, double ax, double az = 0) {
  State s = State::rest(m);
  s.q = {x, z};
  s.a = {ax, az};
  return s;
}

TEST(Deflection, CantileverColumnTipLoadIsFL3Over3EI) {
  const Model m = compile_scenario(column(), "column.toml");
  for (const double z : {0.0, 0.25}) {
    const StructureResponse r = structure_response(m, at(m, 0.5, z, 5));
    const double L = 0.6 - z;  // the column slides up through O2: less of it hangs free
    const MemberResponse& c = r.axis[1];
    ASSERT_TRUE(c.present);
    EXPECT_FALSE(r.axis[0].present);
    EXPECT_NEAR(c.length, L, 1e-12);
    // d'Alembert: the gripper lags, -m a along X; a force along X bends the column about Y,
    // I_bending's second value (Z's transverse axes are X and Y)
    const double F = kMass * 5;
    EXPECT_NEAR(c.tool_W.x(), -F * L * L * L / (3 * kE * 2e-7), 1e-12);
    EXPECT_NEAR(c.tool_W.y(), 0, 1e-15);
    EXPECT_NEAR(c.tool_W.z(), 0, 1e-15);  // gravity along the column does not bend it
    EXPECT_NEAR((r.total_W - c.tool_W).norm(), 0, 1e-18);
    // the lower frequency is in the plane of the smaller I, the tip mass with 33/140 of the column
    const double f = std::sqrt(3 * kE * 2e-7 / (L * L * L) / (kMass + 33.0 / 140 * kMpl * L)) / (2 * std::numbers::pi);
    EXPECT_NEAR(c.first_Hz, f, 1e-9 * f);
    EXPECT_NEAR(c.effective_mass, 33.0 / 140 * kMpl * L, 1e-12);
    // all of it is inertial: released at the end of the move
    EXPECT_NEAR(c.settling_amplitude, std::abs(c.tool_W.x()), 1e-15);
  }
}

TEST(Deflection, ALoadOffTheColumnsAxisTwistsAndBendsIt) {
  // the gripper 100 mm off the column along Y: X's acceleration twists the column by
  // T = F * 0.1 m over G J, turning the tool point (on the gripper) about Z
  std::string text = column();
  const std::string on_axis = R"(com = ["0 mm", "0 mm", "-600 mm"])";
  text.replace(text.find(on_axis), on_axis.size(), R"(com = ["0 mm", "100 mm", "-600 mm"])");
  const Model m = compile_scenario(text, "column.toml");
  const StructureResponse r = structure_response(m, at(m, 0, 0, 5));
  const double F = kMass * 5, L = 0.6, GJ = 6.5e4;
  // torque about +Z of -F along X at +0.1 Y: (0.1 y) x (-F x) = +0.1 F z; the tool at +0.1 Y moves
  // by theta z x (0.1 y) = -0.1 theta along X
  const double theta = 0.1 * F * L / GJ;
  EXPECT_NEAR(r.axis[1].tool_W.x(), -F * L * L * L / (3 * kE * 2e-7) - 0.1 * theta, 1e-12);
  // the gripper's weight at 0.1 m off the column bends it by its moment M = -0.1 m g about X
  // (I_bending's first value): M L^2 / 2EI, towards -Y (the gripper's side sinks)
  EXPECT_NEAR(r.axis[1].tool_W.y(), -0.1 * kMass * kG * L * L / (2 * kE * kI), 1e-12);
}

// a Y beam of 2 m between X's carriages; Y's carriage (40 kg) travels along it
const char* kSpan = R"(name = "span"
[[axis]]
name = "X"
direction = [1, 0, 0]
range = ["0 mm", "2000 mm"]
v_max = "2 m/s"
a_max = "5 m/s^2"
[[axis]]
name = "Y"
direction = [0, 1, 0]
range = ["-800 mm", "800 mm"]
v_max = "2 m/s"
a_max = "4 m/s^2"
[axis.structure]
E = "210 GPa"
I_bending = ["2e6 mm^4", "3e6 mm^4"]
mass_per_length = "15 kg/m"
length = "2000 mm"
[[body]]
name = "beam"
axis = "X"
mass = "30 kg"
com = ["0 mm", "0 mm", "0 mm"]
[[body]]
name = "carriage"
axis = "Y"
mass = "40 kg"
com = ["0 mm", "0 mm", "0 mm"]
)";

TEST(Deflection, SimplySupportedSpanWithItsCarriageInTheMiddleIsFL3Over48EI) {
  // Y's carriage in the middle of its travel
  const Model m = compile_scenario(kSpan, "span.toml");
  const double L = 2, EIx = kE * 2e-6, EIz = kE * 3e-6;
  State s = State::rest(m);
  s.a = {3, 0};
  const StructureResponse r = structure_response(m, s);
  const MemberResponse& y = r.axis[1];
  // gravity (along Z) bends Y's beam about X (I_bending's first value: Y's transverse axes are X
  // and Z), X's acceleration about Z
  EXPECT_NEAR(y.tool_W.z(), -40 * kG * L * L * L / (48 * EIx), 1e-12);
  EXPECT_NEAR(y.tool_W.x(), -40 * 3 * L * L * L / (48 * EIz), 1e-12);
  // first frequency: the carriage at the centre with 17/35 of the span (Rayleigh), the lower plane
  const double f = std::sqrt(48 * EIx / (L * L * L) / (40 + 17.0 / 35 * 15 * L)) / (2 * std::numbers::pi);
  EXPECT_NEAR(y.first_Hz, f, 1e-9 * f);
  // off centre, at a from the first support: F a^2 b^2 / (3 EI L)
  s.q = {0, 0.5};
  const double a = 1.5, b = 0.5;
  EXPECT_NEAR(structure_response(m, s).axis[1].tool_W.z(), -40 * kG * a * a * b * b / (3 * EIx * L), 1e-12);
}

TEST(Deflection, SettlingTimeIsTheAmplitudesDecayToTheBand) {
  const Model m = compile_scenario(column("[requirements]\nsettle_to = \"0.01 mm\"\ndamping = 0.05\n"), "column.toml");
  const MemberResponse c = structure_response(m, at(m, 0, 0, 5)).axis[1];
  const double w = 2 * std::numbers::pi * c.first_Hz;
  EXPECT_NEAR(c.settling_s, std::log(c.settling_amplitude / 1e-5) / (0.05 * w), 1e-9);
}

TEST(Deflection, WorstOverTheSweepIsTheLongestColumnAtFullAcceleration) {
  const Model m = compile_scenario(column("[requirements]\ndeflection = \"0.1 mm\"\n"), "column.toml");
  const WorstDeflection w = worst_deflection(m);
  // X at +-5 m/s^2 with Z at 0 (600 mm free); Z's own acceleration is along the column
  EXPECT_NEAR(w.total, kMass * 5 * 0.216 / (3 * kE * 2e-7), 1e-12);
  EXPECT_NEAR(w.state.q[1], 0, 1e-15);
  EXPECT_EQ(w.states, 9 * 4 * 2);
}

// Each member's worst over the sweep (gantry envelope's structure) against a dense sweep of its
// positions: the span's deflection and its lowest frequency peak with the carriage in the middle,
// which the sweep's three points per axis hold.
TEST(Deflection, EachMembersWorstAgainstADenseSweep) {
  const Model m = compile_scenario(kSpan, "span.toml");
  const WorstDeflection w = worst_deflection(m);
  double dmax = 0, fmin = std::numeric_limits<double>::infinity();
  State s = State::rest(m);
  for (const bool payload : {true, false})
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 40; ++j)
        for (const double ax : {-5.0, 5.0})
          for (const double ay : {-4.0, 4.0}) {
            s.payload = payload, s.q = {0.5 * i, -0.8 + 0.04 * j}, s.a = {ax, ay};
            const MemberResponse y = structure_response(m, s).axis[1];
            dmax = std::max(dmax, y.tool_W.norm()), fmin = std::min(fmin, y.first_Hz);
          }
  ASSERT_EQ(w.axis_max.size(), 2u);
  EXPECT_NEAR(w.axis_max[1], dmax, 1e-15);
  EXPECT_NEAR(w.axis_min_Hz[1], fmin, 1e-9 * fmin);
  EXPECT_NEAR(w.axis_max_at[1].q[1], 0, 1e-15);  // the carriage in the middle
  EXPECT_EQ(w.axis_max[0], 0);                   // X has no member
  // the closed form there: the carriage's weight and X's 5 m/s^2, F L^3 / 48 EI in each plane
  const double L = 2, wz = 40 * kG * L * L * L / (48 * kE * 2e-6), wx = 40 * 5 * L * L * L / (48 * kE * 3e-6);
  EXPECT_NEAR(w.axis_max[1], std::hypot(wz, wx), 1e-12);
}

}  // namespace
}  // namespace gantry
