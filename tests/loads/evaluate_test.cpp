// The corrected method's identities: pure gravity at rest, equilibrium of every roller set and
// drive, invariance of the resultant under a change of reduction point, symmetry, closed forms.
#include "gantry/loads/evaluate.hpp"

#include <gtest/gtest.h>

#include "gantry/io/scenario.hpp"
#include "gantry/model/finalize.hpp"
#include "support/models.hpp"

namespace gantry {
namespace {

using testing::ReferenceModel;
using testing::vertical_slide;

TEST(Evaluate, TenKilogramsAtRestOnAVerticalAxis) {
  const Model m = vertical_slide(10);
  Data d(m);
  evaluate_loads(m, State::rest(m), d);
  EXPECT_NEAR((d.axis[0].centre_load_W.force - Vector3(0, 0, -98.1)).norm(), 0, 1e-12);
  EXPECT_NEAR(d.axis[0].drive, 98.1, 1e-12);
  // the weight 0.3 m off the centre along X: M = r x F = (0.3,0,-1) x (0,0,-98.1) = (0, 29.43, 0)
  EXPECT_NEAR(d.axis[0].centre_load_W.moment.y(), 29.43, 1e-12);
}

TEST(Evaluate, AccelerationUpAddsToWeight) {
  const Model m = vertical_slide(10);
  State s = State::rest(m);
  s.a[0] = 2.5;
  Data d(m);
  evaluate_loads(m, s, d);
  EXPECT_NEAR(d.axis[0].drive, 10 * (9.81 + 2.5), 1e-12);
}

TEST(Evaluate, PositionMovesTheBodyNotTheFixedCentre) {
  Model m = vertical_slide(10);
  m.axes[0].centre_moves = false;  // rollers fixed, rail moving: the lever changes with the stroke
  State s = State::rest(m);
  s.q[0] = 0.5;
  Data d(m);
  evaluate_loads(m, s, d);
  EXPECT_NEAR((body_com_W(m, d, 0) - Vector3(0.3, 0, -0.5)).norm(), 0, 1e-15);
  EXPECT_NEAR(d.axis[0].p_WO.norm(), 0, 1e-15);
}

TEST(Evaluate, RotaryAxisDriveIsInertiaTimesAngularAcceleration) {
  // paper 3.2: M_z4 = J eps4; a cylinder of 80 kg, R = 0.1 m: J = 0.4 kg m^2, plus an eccentric
  // 5 kg point at 0.12 m: J = 5 * 0.0144 (parallel axis)
  Model m;
  Axis c;
  c.name = "C";
  c.kind = AxisKind::rotary;
  c.direction = Vector3::UnitZ();
  c.origin = {0.5, 0.2, 0};
  c.centre_at = c.origin;
  c.v_max = 6, c.a_max = 20, c.d_max = 20;
  m.axes.push_back(c);
  Body cyl;
  cyl.name = "cyl";
  cyl.mass = 80;
  cyl.com = {0.5, 0.2, -0.3};
  cyl.inertia = Vector3(1, 1, 0.4).asDiagonal();
  Body finger = cyl;
  finger.name = "finger";
  finger.mass = 5;
  finger.com = {0.62, 0.2, -0.3};
  finger.inertia.setZero();
  m.bodies = {cyl, finger};
  finalize_model(m);
  State s = State::rest(m);
  s.a[0] = 20.94;
  Data d(m);
  evaluate_loads(m, s, d);
  EXPECT_NEAR(d.axis[0].drive, (0.4 + 5 * 0.12 * 0.12) * 20.94, 1e-10);
  // with a speed and no acceleration, the finger's centripetal pull m w^2 r shows, the torque vanishes
  s.a[0] = 0;
  s.v[0] = 2 * M_PI;
  evaluate_loads(m, s, d);
  EXPECT_NEAR(d.axis[0].drive, 0, 1e-10);
  EXPECT_NEAR(d.axis[0].centre_load_W.force.x(), 5 * 4 * M_PI * M_PI * 0.12, 1e-9);
}

TEST_F(ReferenceModel, PureGravityAtZeroAcceleration) {
  Data d(model);
  State s = State::rest(model);
  evaluate_loads(model, s, d);
  double total = 0;
  for (const Body& b : model.bodies) total += b.mass;
  EXPECT_NEAR((d.axis[0].centre_load_W.force - Vector3(0, 0, -total * 9.81)).norm(), 0, 1e-9);
  for (int k = 0; k < model.n_axes(); ++k) {
    EXPECT_NEAR(d.axis[k].centre_load_W.force.head<2>().norm(), 0, 1e-12);
    EXPECT_NEAR(d.axis[k].centre_load_W.moment.z(), 0, 1e-12);  // gravity has no moment about a vertical
  }
}

TEST_F(ReferenceModel, ResultantIsInvariantUnderChangeOfReductionPoint) {
  Model moved = model;
  const Vector3 shift(0.25, -0.4, 0.1);
  for (Axis& a : moved.axes) a.centre_at += shift;
  State s = State::rest(model);
  for (int k = 0; k < 4; ++k) s.a[k] = model.axes[k].a_max;
  s.v[3] = 3;
  Data d0(model), d1(moved);
  evaluate_loads(model, s, d0);
  evaluate_loads(moved, s, d1);
  for (int k = 0; k < model.n_axes(); ++k) {
    const Wrench& w0 = d0.axis[k].centre_load_W;
    const Wrench& w1 = d1.axis[k].centre_load_W;
    EXPECT_NEAR((w0.force - w1.force).norm(), 0, 1e-9);
    const Vector3 expected = w0.moment - (d1.axis[k].p_WO - d0.axis[k].p_WO).cross(w0.force);
    EXPECT_NEAR((w1.moment - expected).norm(), 0, 1e-9 * w0.moment.norm());
  }
}

TEST_F(ReferenceModel, ExternalLoadCountsInEveryCentreOutboard) {
  Model with = model;
  ExternalLoad press;
  press.body = model.body_index("object");
  press.point = model.bodies[press.body].com;
  press.force = {0, 0, -500};
  with.loads.push_back(press);
  finalize_model(with);
  State s = State::rest(model);
  Data d0(model), d1(with);
  evaluate_loads(model, s, d0);
  evaluate_loads(with, s, d1);
  for (int k = 0; k < model.n_axes(); ++k) {
    EXPECT_NEAR(d1.axis[k].centre_load_W.force.z() - d0.axis[k].centre_load_W.force.z(), -500, 1e-9);
    const Vector3 r = press.point - d0.axis[k].p_WO;
    EXPECT_NEAR((d1.axis[k].centre_load_W.moment - d0.axis[k].centre_load_W.moment - r.cross(press.force)).norm(), 0,
                1e-9);
  }
}

TEST_F(ReferenceModel, PayloadOffRemovesTheObject) {
  State s = State::rest(model);
  Data on(model), off(model);
  evaluate_loads(model, s, on);
  s.payload = false;
  evaluate_loads(model, s, off);
  EXPECT_NEAR(off.axis[2].drive - on.axis[2].drive, -80 * 9.81, 1e-9);
}

TEST_F(ReferenceModel, StateOfTheWrongSizeThrows) {
  State s = State::rest(model);
  s.q.pop_back();
  Data d(model);
  EXPECT_THROW(evaluate_loads(model, s, d), PreconditionError);
  s = State::rest(model);
  s.a[1] = std::nan("");
  EXPECT_THROW(evaluate_loads(model, s, d), PreconditionError);
}

}  // namespace
}  // namespace gantry
