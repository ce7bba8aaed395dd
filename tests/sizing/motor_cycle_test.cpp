// The motors over the cycle by hand, on drive_check_test's slide (100 kg along X, no friction, no
// gravity along the axis; 2 m/s, 4 m/s^2, two moves of 2 m with 0.5 s dwells, 4 s) with the inline
// train (m 2 z 25 pinion, 5:1 of efficiency 1, rotor 5e-4 kg*m^2), k_T = 0.6 N*m/A and a winding
// of 2 ohm line to line:
//   - speeding up or braking the motor gives 2.4 N*m (4 A), at the top speed 400 rad/s;
//   - each speeding up puts in m v^2 / 2 + J w^2 / 2 = 200 + 40 = 240 J, each braking returns
//     as much: 480 J in and 480 J back over the cycle;
//   - copper losses 1.5 x 2 ohm x (4 A)^2 = 48 W for the 2 s of speeding up and braking: 96 J;
//   - at [duty] 60 cycles an hour, 16 h a day, 250 days a year: 240 000 cycles of 480 + 96 J,
//     38.4 kWh a year.
#include "gantry/sizing/motor_cycle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gantry/io/scenario.hpp"
#include "sizing_fixture.hpp"

namespace gantry {
namespace {

std::string scenario(const std::string& motor_extra, const std::string& duty) {
  return std::string(testing::kSlideAxis) + testing::kInlineTrain + motor_extra + testing::kSlideBodyAndCycle + duty;
}

constexpr const char* kDuty = "[duty]\ncycles_per_hour = 60\nhours_per_day = 16\ndays_per_year = 250\n";

TEST(MotorCycle, SeriesAndEnergyByHand) {
  const testing::SizingCase c(scenario("torque_constant = \"0.6 N*m/A\"\nwinding_resistance = \"2 ohm\"\n", kDuty));
  const std::vector<MotorCycle> ms = motor_cycle(c.model, shipped_catalogs(), c.history);
  ASSERT_EQ(ms.size(), 1u);
  const MotorCycle& m = ms[0];
  EXPECT_EQ(m.motor, "M");
  EXPECT_TRUE(m.copper);
  // at t = 0.25 s the slide speeds up at v = 1 m/s: w = 200 rad/s, 2.4 N*m, 4 A, 480 + 48 W
  const size_t i = 250;
  ASSERT_NEAR(c.history.t[i], 0.25, 1e-12);
  EXPECT_NEAR(m.speed[i], 200, 1e-9);
  EXPECT_NEAR(m.torque[i], 2.4, 1e-9);
  EXPECT_NEAR(m.current[i], 4, 1e-9);
  EXPECT_NEAR(m.power[i], 2.4 * 200 + 48, 1e-9);
  // the samples at each torque step share it over one 1 ms interval
  EXPECT_NEAR(m.energy.mechanical, 480, 1.0);
  EXPECT_NEAR(m.energy.returned, 480, 1.0);
  ASSERT_TRUE(m.energy.copper.has_value());
  EXPECT_NEAR(*m.energy.copper, 96, 0.5);
  EXPECT_EQ(m.energy.friction, 0);
  EXPECT_NEAR(m.energy.drawn(), 576, 1.5);
  const std::optional<YearlyEnergy> y = yearly_energy(c.model, c.plan.duration, ms);
  ASSERT_TRUE(y.has_value());
  EXPECT_DOUBLE_EQ(y->cycles_per_year, 240000);
  EXPECT_NEAR(y->kWh, m.energy.drawn() * 240000 / 3.6e6, 1e-12);
  EXPECT_NEAR(y->kWh, 38.4, 0.1);
}

// without a winding resistance the power is the mechanical one and there is no copper loss;
// without k_T there is no current either; without hours a year no yearly energy
TEST(MotorCycle, WhatTheMotorDoesNotGiveIsLeftOut) {
  const testing::SizingCase c(scenario("torque_constant = \"0.6 N*m/A\"\n", ""));
  std::vector<MotorCycle> ms = motor_cycle(c.model, shipped_catalogs(), c.history);
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_FALSE(ms[0].copper);
  EXPECT_FALSE(ms[0].energy.copper.has_value());
  EXPECT_NEAR(ms[0].power[250], 480, 1e-9);
  EXPECT_FALSE(yearly_energy(c.model, c.plan.duration, ms).has_value());
  const testing::SizingCase bare(scenario("", ""));
  ms = motor_cycle(bare.model, shipped_catalogs(), bare.history);
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_TRUE(ms[0].current.empty());
  // an axis without a named train has no motor series
  const testing::SizingCase unnamed = testing::slide();
  EXPECT_TRUE(motor_cycle(unnamed.model, shipped_catalogs(), unnamed.history).empty());
}

TEST(MotorCycle, CopperLossOfAThreePhaseWinding) {
  // three phases of R_LL / 2 each carry I: 3 x 1 ohm x (2 A)^2
  EXPECT_DOUBLE_EQ(copper_loss(2, 2), 12);
}

}  // namespace
}  // namespace gantry
