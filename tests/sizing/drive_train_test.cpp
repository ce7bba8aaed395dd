// The drive-train formulas against published servo sizing examples, at their printed precision:
// - Yaskawa, "Capacity Selection Example for a Rotary Servomotor: For Speed Control" (Sigma-7
//   product manual, section 2.1.1; 250 kg on a ball screw of lead 10 mm through a 1:2 gear);
// - Yaskawa, the position-control example (Sigma-7 manual 2.1.2 inputs, Sigma-II manual 12.1
//   results with the SGMPH-02A motor; 80 kg, lead 5 mm, direct);
// - Yaskawa Sigma-II SGMVH manual 11.1.1 (500 kg, lead 10 mm, direct);
// - Parker NK servomotor manual PVD 3664, 3.1.3 (RMS torque);
// - Guedel, Racks and Pinions catalog 02.20: normal and transverse pitches of its helical teeth.
#include "gantry/sizing/drive_train.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gantry/core/error.hpp"

namespace gantry {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.8;  // Yaskawa's examples use 9.8 m/s^2

// motor speed [rad/s] of N rpm
double rpm(double n) { return n * 2 * kPi / 60; }

TEST(YaskawaSpeedControlExample, LoadTorqueInertiaSpeedAndRms) {
  // lead 10 mm through 1/R = 1/2: 5 mm per motor turn; eta = 0.9, mu = 0.2, m = 250 kg
  const Transmission t{0.010 / 2, 0.9, 0};
  const double friction = 0.2 * 250 * kG;
  EXPECT_NEAR(motor_torque_for_load(friction, 1, t), 0.43, 0.005);  // printed TL = 0.43 N*m
  EXPECT_NEAR(reflected_inertia(250, t), 1.58e-4, 0.005e-4);        // printed JL1 = 1.58e-4 kg*m^2
  EXPECT_NEAR(motor_speed(15.0 / 60, t), rpm(3000), 1e-9);          // printed nM = 3000 min^-1
  // the printed torque diagram: 1.23 N*m for 0.1 s, 0.43 for 1.0 s, -0.37 for 0.1 s, at rest for
  // the rest of the 1.5 s cycle: printed Trms = 0.483 N*m
  EXPECT_NEAR(rms_torque({1.23, 0.43, -0.37, 0}, {0.1, 1.0, 0.1, 0.3}), 0.483, 0.0005);
}

TEST(YaskawaPositionControlExample, StartingBrakingAndRmsTorque) {
  const Transmission screw{0.005, 0.9, 0};
  const double TL = motor_torque_for_load(0.2 * 80 * kG, 1, screw);
  EXPECT_NEAR(TL, 0.139, 0.0005);                                  // printed TL = 0.139 N*m
  EXPECT_NEAR(reflected_inertia(80, screw), 0.507e-4, 0.0005e-4);  // printed JL1 = 0.507e-4
  // SGMPH-02A: JM = 0.209e-4; the load's JL = 1.25e-4 (printed); 3000 min^-1 in ta = td = 0.1 s
  const Transmission with_load{0.005, 0.9, 1.25e-4};
  const double alpha = rpm(3000) / 0.1;
  // the manual carries its rounded TL = 0.139 into TP and TS (unrounded, TS would read 0.3197)
  const double TP = motor_torque(0.139, 0.209e-4, alpha, with_load);
  const double TS = motor_torque(-0.139, 0.209e-4, alpha, with_load);             // braking: the friction helps
  EXPECT_NEAR(TP, 0.597, 0.0005);                                                 // printed TP = 0.597 N*m
  EXPECT_NEAR(TS, 0.319, 0.0005);                                                 // printed TS = 0.319 N*m
  EXPECT_NEAR(rms_torque({TP, TL, TS, 0}, {0.1, 0.9, 0.1, 0.4}), 0.205, 0.0005);  // printed Trms
  // the SGMPH's 2048-line encoder counted 4 times a line: 5 mm / 8192 counts at the table
  EXPECT_NEAR(resolution_at_axis(2048 * 4, screw), 0.005 / 8192, 1e-15);
}

TEST(YaskawaSgmvhExample, LoadTorqueAndLinearInertia) {
  const Transmission t{0.010, 0.9, 0};
  EXPECT_NEAR(motor_torque_for_load(0.2 * 500 * kG, 1, t), 1.73, 0.005);  // printed TL = 1.73 N*m
  EXPECT_NEAR(reflected_inertia(500, t), 12.7e-4, 0.05e-4);               // printed JL1 = 12.7e-4
}

TEST(ParkerRmsExample, TwoSecondsAtZeroAndTwoAtTen) {
  EXPECT_NEAR(rms_torque({0, 10}, {2, 2}), 7.07, 0.005);  // printed Mrms = 7.07 N*m
}

TEST(Pinion, GuedelTransversePitchesOfItsHelicalTeeth) {
  // transverse pitch pi d / z = pi m_n / cos(beta); Guedel's helix angle 19 deg 31' 42"
  const double beta = (19 + 31 / 60.0 + 42 / 3600.0) * kPi / 180;
  const double modules[] = {2, 3, 4, 5, 6};
  const double printed_pt[] = {6.66, 10.0, 13.33, 16.66, 20.0};  // mm
  // the catalog cuts its pitches to 0.01 mm (6.6667 prints as 6.66)
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(std::floor(kPi * pinion_pitch_diameter(modules[i] * 1e-3, 1, beta) * 1e5) / 100, printed_pt[i], 1e-9)
        << modules[i];
  EXPECT_DOUBLE_EQ(pinion_pitch_diameter(0.003, 20), 0.060);  // spur: d = m z
}

TEST(RackAndPinion, AtlantaPermissibleForceAndPinionTorqueByHand) {
  // F_perm = F_table / (K_A S_B f_n L_KHbeta) = 10 kN / (1.25 x 1.2 x 1.05 x 1.2) = 5291 N
  const RackRating r{10000, 1.25, 1.2, 1.05, 1.2};
  EXPECT_NEAR(permissible_rack_force(r), 10000 / 1.89, 1e-9);
  EXPECT_DOUBLE_EQ(pinion_torque(3000, 0.06), 90);
  EXPECT_THROW(permissible_rack_force(RackRating{0, 1, 1, 1, 1}), PreconditionError);
}

// a brake stop from 2 m/s through s = 31.42 mm a motor turn (r = s / 2 pi = 5 mm): 3 N*m against
// 0.4905 N*m of weight on 7.5e-4 kg*m^2 decelerates the axis at (3 - 0.4905) / 7.5e-4 x 5 mm =
// 16.73 m/s^2, and it stops in v^2 / (2 a) = 119.5 mm
TEST(DriveTrain, BrakeStoppingDistanceClosedForm) {
  const Transmission t{kPi * 0.050 / 5, 1, 0};
  const double a = (3 - 0.4905) / 7.5e-4 * 0.005;
  EXPECT_NEAR(brake_stopping_distance(2, 3, 0.4905, 7.5e-4, t), 4 / (2 * a), 1e-12);
  EXPECT_NEAR(brake_stopping_distance(2, 3, 0.4905, 7.5e-4, t), 0.119546, 1e-6);
  EXPECT_TRUE(std::isinf(brake_stopping_distance(2, 0.4, 0.4905, 7.5e-4, t)));  // too weak to stop it
  EXPECT_THROW(brake_stopping_distance(2, 3, 0.4905, 0, t), PreconditionError);
}

TEST(DriveTrain, RackTransmissionAndCurrentByHand) {
  // a pinion of d = 60 mm behind a 10:1 gearbox: pi 60 / 10 = 18.85 mm per motor turn
  const Transmission t{kPi * 0.060 / 10, 0.95, 0};
  EXPECT_NEAR(motor_torque_for_load(1000, 1, t), 1000 * 0.003 / 0.95, 1e-12);   // F d / (2 i eta)
  EXPECT_NEAR(motor_torque_for_load(1000, -1, t), 1000 * 0.003 * 0.95, 1e-12);  // braking
  EXPECT_NEAR(reflected_inertia(100, t), 100 * 0.003 * 0.003, 1e-15);           // m (d / 2i)^2
  EXPECT_DOUBLE_EQ(motor_current(3.18, 0.636), 5.0);
  EXPECT_THROW(motor_speed(1, Transmission{0, 1, 0}), PreconditionError);
  EXPECT_THROW(motor_torque_for_load(1, 1, Transmission{1, 1.5, 0}), PreconditionError);
}

}  // namespace
}  // namespace gantry
