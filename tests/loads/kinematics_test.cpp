// Forward kinematics against closed forms: a linear axis translates, a rotary axis turns its
// outboard points about its line, and a point on a spinning, accelerating arm has the
// tangential and centripetal accelerations of circular motion, with the carrier's translation
// added.
#include "gantry/loads/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gantry/model/finalize.hpp"

namespace gantry {
namespace {

constexpr double pi = std::numbers::pi;

// X linear along x, then C rotary about a vertical line through (1, 2, 0), one body on each
Model slide_and_turntable() {
  Model m;
  Axis x;
  x.name = "X";
  x.direction = Vector3::UnitX();
  x.range_min = -5, x.range_max = 5, x.v_max = 1, x.a_max = 2, x.d_max = 2;
  Axis c;
  c.name = "C";
  c.kind = AxisKind::rotary;
  c.direction = Vector3::UnitZ();
  c.origin = {1, 2, 0};
  c.centre_at = c.origin;
  c.range_min = -10, c.range_max = 10, c.v_max = 5, c.a_max = 10, c.d_max = 10;
  m.axes = {x, c};
  Body carriage;
  carriage.name = "carriage";
  carriage.axis = 0;
  carriage.mass = 10;
  Body arm;
  arm.name = "arm";
  arm.axis = 1;
  arm.mass = 1;
  arm.com = {1.5, 2, 0};
  m.bodies = {carriage, arm};
  finalize_model(m);
  return m;
}

TEST(Kinematics, LinearAxisTranslatesItsLink) {
  const Model m = slide_and_turntable();
  Data d(m);
  State s = State::rest(m);
  s.q[0] = 0.7, s.v[0] = 0.3, s.a[0] = -1.5;
  compute_kinematics(m, s, d);
  EXPECT_NEAR((d.link_pose_W[0].p - Vector3(0.7, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((d.link_pose_W[0].R - Matrix3::Identity()).norm(), 0, 0);
  EXPECT_NEAR((link_point_acc_W(d, 0, Vector3(3, 4, 5)) - Vector3(-1.5, 0, 0)).norm(), 0, 1e-15);
}

TEST(Kinematics, RotaryAxisTurnsAboutItsLine) {
  const Model m = slide_and_turntable();
  Data d(m);
  State s = State::rest(m);
  s.q[0] = 0.25;  // the turntable rides on X
  s.q[1] = pi / 2;
  compute_kinematics(m, s, d);
  // the arm's point 0.5 m along +x from the line turns to 0.5 m along +y, the line moved by 0.25
  const Vector3 p = body_com_W(m, d, 1);
  EXPECT_NEAR((p - Vector3(1.25, 2.5, 0)).norm(), 0, 1e-14);
  const Matrix3 Rz = (Matrix3() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();
  EXPECT_NEAR((d.link_pose_W[1].R - Rz).norm(), 0, 1e-15);
}

TEST(Kinematics, SpinningArmHasCircularMotionsAccelerations) {
  const Model m = slide_and_turntable();
  Data d(m);
  State s = State::rest(m);
  s.q[1] = pi / 6, s.v[1] = 3, s.a[1] = 4;  // w = 3 rad/s, alpha = 4 rad/s^2
  s.a[0] = 2;                               // the carrier accelerates along x
  compute_kinematics(m, s, d);
  const double r = 0.5, th = pi / 6;
  const Vector3 radial(std::cos(th), std::sin(th), 0), tangential(-std::sin(th), std::cos(th), 0);
  const Vector3 expected = Vector3(2, 0, 0) + 4 * r * tangential - 9 * r * radial;  // a0 + alpha r t - w^2 r e_r
  EXPECT_NEAR((body_com_acc_W(m, d, 1) - expected).norm(), 0, 1e-13);
  EXPECT_NEAR((d.omega_W[1] - Vector3(0, 0, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((d.alpha_W[1] - Vector3(0, 0, 4)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace gantry
