// The seed paper's printed formulas (Nicolescu & Coman, sections 3.2 to 3.4) with only the
// extraction fixes listed in docs/theory.md, for comparison with the corrected method.
#pragma once

#include <array>
#include <string>

#include "gantry/core/types.hpp"
#include "gantry/model/model.hpp"

namespace gantry {

// Everything the printed formulas use, in SI units (the letters in m, not mm: erratum E16).
struct PaperInput {
  PaperScheme letters;               // a..w, L1..L3, B1..B3 [m]
  std::array<double, 6> m{};         // m1 object, m2 effector, m3 orientation system, m4 vertical
                                     // element, m5 carriage, m6 beam [kg]
  double g = 9.81;                   // [m/s^2]
  double mu = 0;                     // friction coefficient [-]
  double a_X = 0, a_Y = 0, a_Z = 0;  // acceleration magnitudes of axes 1, 2, 3 [m/s^2]
  double eps4 = 0;                   // angular acceleration magnitude of axis 4 [rad/s^2]
  double J_object = 0;               // J_z ob = m R^2 / 2 [kg*m^2]
  double J_effector = 0;             // J_z ef body + 2 J_z finger [kg*m^2]
  double J_flange = 0;               // J_adapt flange = m R^2 (the paper's thin ring) [kg*m^2]
};

// One roller's loads as the paper's algebra gives them (section 3.4, magnitude reading).
struct PaperRoller {
  std::string name;   // "T1" .. "T8"
  double radial = 0;  // [N]
  double axial = 0;   // [N]
};

struct PaperResult {
  // reduced loads of section 3.3, printed signs (the paper's single sense case)
  Wrench O1, O2, O3;                                      // [N, N*m], world axes
  std::array<PaperRoller, 4> axis3;                       // T1..T4 (section 3.4, axis 3)
  std::array<PaperRoller, 4> axis2;                       // T5..T8 (section 3.4, axis 2)
  double friction_Z = 0, friction_Y = 0, friction_X = 0;  // section 3.3 friction, literal [N]
  double drive_Z = 0, drive_Y = 0, drive_X = 0;           // |F_Z_O1| + F_f1Z, ... [N]
  double Mz4 = 0;                                         // axis-4 resistive inertial torque, section 3.2 [N*m]
};

// Evaluates the printed formulas. The roller algebra is fed with magnitudes |F|, |M| (the reading
// the authors intended: senses were chosen beforehand for the worst case).
PaperResult paper_loads(const PaperInput& input);

}  // namespace gantry
