// The drive-train check by hand on a 100 kg carriage along X (no friction, no gravity along the
// axis): the drive force is m a = 400 N while it accelerates or brakes at 4 m/s^2, 0 at cruise and
// rest. Through a spur pinion m 2, z 25 (d = 50 mm) and a 5:1 gearbox of efficiency 1, the motor
// turns pi d / 5 = 31.4 mm of travel a revolution, so
//   - load torque F d / (2 i) = 400 x 0.005 = 2 N*m, rotor alpha = 2 pi a / s = 800 rad/s^2,
//   - with a rotor of 5e-4 kg*m^2: peak torque 2 + 0.4 = 2.4 N*m,
//   - RMS over the 4 s cycle, 2 s of it accelerating or braking: 2.4 sqrt(2 / 4),
//   - top speed 2 m/s: 2 pi 2 / s = 400 rad/s = 3819.7 rpm,
//   - load inertia 100 kg (s / 2 pi)^2 = 2.5e-3 kg*m^2: 5 times the rotor's.
#include "gantry/sizing/drive_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sizing_fixture.hpp"

namespace gantry {
namespace {

const ComponentCheck& check(const std::vector<ComponentVerdict>& vs, const std::string& kind, const std::string& name) {
  for (const ComponentVerdict& v : vs)
    if (to_string(v.kind) == kind)
      for (const ComponentCheck& c : v.checks)
        if (c.check == name) return c;
  throw std::runtime_error("no check " + kind + "." + name);
}

DriveTrainSpec spec() {
  DriveTrainSpec s;
  s.pinion = PinionRating{"m2 z25", 0.002, 0, 25, RackRating{1000, 1, 1, 1, 1}};
  s.gearbox = GearboxRating{"5:1", 5, 1.0, 15, 60, 6000 * 2 * std::numbers::pi / 60, 0};
  s.motor = MotorRating{"M", 2.0, 3.0, 4000 * 2 * std::numbers::pi / 60, 5e-4, 0.6, 0};
  s.encoder_counts = 8192;
  s.drive_continuous_current = 3.0;
  s.drive_peak_current = 9.0;
  return s;
}

TEST(DriveCheck, RackPinionGearboxMotorByHand) {
  const testing::SizingCase c = testing::slide();
  const std::vector<ComponentVerdict> vs = check_drive_train(c.model, 0, spec(), c.envelope, c.plan, c.history);
  EXPECT_NEAR(check(vs, "pinion", "tangential_force_N").value, 400, 1e-9);
  EXPECT_NEAR(check(vs, "pinion", "tangential_force_N").margin, 1000.0 / 400 - 1, 1e-9);
  EXPECT_NEAR(check(vs, "pinion", "pinion_torque_Nm").value, 400 * 0.025, 1e-9);
  EXPECT_NEAR(check(vs, "gearbox", "peak_torque_Nm").value, 10, 1e-9);
  EXPECT_NEAR(check(vs, "gearbox", "stop_torque_Nm").value, 3.0 * 5, 1e-12);  // motor peak x i x eta
  EXPECT_NEAR(check(vs, "motor", "peak_torque_Nm").value, 2.4, 1e-9);
  // the trapezoidal rule over 1 ms samples smears each of the 8 torque steps over one interval
  EXPECT_NEAR(check(vs, "motor", "rms_torque_Nm").value, 2.4 * std::sqrt(0.5), 2e-3);
  EXPECT_NEAR(check(vs, "motor", "speed_rpm").value, 2 * 60 / (std::numbers::pi * 0.01), 1e-6);
  EXPECT_NEAR(check(vs, "motor", "inertia_ratio").value, 5, 1e-9);
  EXPECT_NEAR(check(vs, "encoder", "resolution_mm").value, std::numbers::pi * 10 / 8192, 1e-12);
  EXPECT_NEAR(check(vs, "servo_drive", "peak_current_A").value, 4, 1e-9);
  for (const ComponentVerdict& v : vs) EXPECT_TRUE(v.pass()) << to_string(v.kind);
  // the peak is at the start of an acceleration: rerunning its state gives 400 N
  const ComponentCheck& pk = check(vs, "motor", "peak_torque_Nm");
  ASSERT_TRUE(pk.governing.has_value());
  EXPECT_NEAR(std::abs(pk.governing->a[0]), 4, 1e-12);
}

TEST(DriveCheck, UndersizedMotorFailsPeakAndRms) {
  const testing::SizingCase c = testing::slide();
  DriveTrainSpec s = spec();
  s.motor.peak_torque = 2.0, s.motor.rated_torque = 1.0;
  const std::vector<ComponentVerdict> vs = check_drive_train(c.model, 0, s, c.envelope, c.plan, c.history);
  EXPECT_FALSE(check(vs, "motor", "peak_torque_Nm").pass);
  EXPECT_FALSE(check(vs, "motor", "rms_torque_Nm").pass);
  EXPECT_NEAR(check(vs, "motor", "peak_torque_Nm").margin, 2.0 / 2.4 - 1, 1e-9);
}

}  // namespace
}  // namespace gantry
