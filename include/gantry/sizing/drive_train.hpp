// The drive train of an axis, from the load at the axis to the motor (paper steps 7 to 9: rack and
// pinion, gearbox, servo motor, encoder, servo drive). SI units: N, m, N*m, kg*m^2, rad/s.
#pragma once

#include <vector>

namespace gantry {

// What turns the motor's rotation into the axis' motion. A linear axis driven by a pinion of
// pitch diameter d through a gearbox of ratio i (motor turns per pinion turn) moves pi d / i per
// motor revolution; a rotary axis through a gearbox turns 2 pi / i.
struct Transmission {
  double travel_per_motor_rev = 0;  // [m/rev] (linear) or [rad/rev] (rotary)
  double efficiency = 1;            // of everything between motor and axis, (0, 1]
  double inertia_at_motor = 0;      // gearbox and pinion or screw (reflected) at the motor shaft [kg*m^2]
  double back_efficiency = 0;       // the efficiency while the load drives the motor back; 0: `efficiency`
};

// pitch diameter of a pinion: d = m_n z / cos(beta) (spur gears: beta = 0)
double pinion_pitch_diameter(double normal_module, int teeth, double helix_angle = 0);

// Motor torque that produces an axis load (force [N] or torque [N*m]) through the transmission:
// T = F s / (2 pi eta) while the motor drives (F v >= 0), T = F s eta' / (2 pi) while the load drives
// the motor back (braking: the losses then help; eta' the back efficiency, a ball screw's own).
// s is the travel per motor revolution.
double motor_torque_for_load(double load, double velocity, const Transmission& t);

// Motor speed for an axis speed [rad/s of the motor]: 2 pi v / s.
double motor_speed(double axis_speed, const Transmission& t);

// Peak motor torque: the load's share plus the motor's own and the transmission's inertia
// accelerated, T = T_load + (J_motor + J_transmission) alpha_motor (Yaskawa, "Formulas Required to
// Select the Servomotor Capacity": T_P = 2 pi N_M (J_M + J_L) / (60 t_a) + T_L, where the load's
// own inertia is in our T_load through the axis' d'Alembert forces).
double motor_torque(double load_torque, double rotor_inertia, double alpha_motor, const Transmission& t);

// RMS of a torque held for given durations: sqrt(sum T_i^2 t_i / sum t_i) (Yaskawa's T_rms;
// Parker NK manual 3.1.3). Throws PreconditionError for sizes that differ or negative times.
double rms_torque(const std::vector<double>& torques, const std::vector<double>& durations);

// Ratio of the load's inertia at the motor shaft to the rotor's: a linear mass m reflects
// m (s / 2 pi)^2, a rotary inertia J reflects J (s / 2 pi)^2 as well (s in rad/rev).
double reflected_inertia(double mass_or_inertia, const Transmission& t);

// Position resolution at the axis of an encoder with this many counts per motor revolution
// [m or rad per count]: s / counts.
double resolution_at_axis(long counts_per_rev, const Transmission& t);

// Rack and pinion by ATLANTA's method: the permissible tangential force of the catalog table,
// reduced by the application factor K_A, the safety S_B, the life factor f_n and the load
// distribution factor L_KHbeta: F_perm = F_table / (K_A S_B f_n L_KHbeta). The feed force must stay
// below it.
struct RackRating {
  double table_force = 0;          // F_u,Tab of the module and face width [N]
  double application_factor = 1;   // K_A, 1.0 to 2.25
  double safety = 1.1;             // S_B, 1.1 to 1.4 "according to experience"
  double life_factor = 1;          // f_n (speed and lubrication)
  double load_distribution = 1.2;  // L_KHbeta: 1.1 counter bearing, 1.2 preloaded, 1.5 not preloaded
};
double permissible_rack_force(const RackRating& r);

// Pinion torque for a tangential force: T = F d / 2.
double pinion_torque(double force, double pitch_diameter);

// An emergency stop on the holding brake from the axis speed v: the brake's torque T_B against the
// load's T_L (the weight at the motor shaft, which keeps driving the axis down) decelerates the
// inertia J at the motor (rotor, transmission and load reflected) at alpha = (T_B - T_L) / J, the
// axis at a = alpha s / 2 pi, over s_stop = v^2 / (2 a) [m or rad]. Infinite where T_B <= T_L (the
// brake cannot stop the load). Throws PreconditionError unless J > 0.
double brake_stopping_distance(double axis_speed, double brake_torque, double load_torque, double inertia_at_motor,
                               const Transmission& t);

// Motor current for a torque: I = T / k_T (k_T: torque constant [N*m/A]).
double motor_current(double torque, double torque_constant);

}  // namespace gantry
