// The corrected method's identities: pure gravity at rest, equilibrium of every roller set and
// drive, invariance of the resultant under a change of reduction point, symmetry, closed forms.
#include "gantry/loads/evaluate.hpp"

#include <gtest/gtest.h>

#include "gantry/io/scenario.hpp"
#include "gantry/model/finalize.hpp"

namespace gantry {
namespace {

Model vertical_slide(double mass) {
  Model m;
  Axis z;
  z.name = "Z";
  z.direction = Vector3::UnitZ();
  z.v_max = 1, z.a_max = 2, z.d_max = 2;
  m.axes.push_back(z);
  Body b;
  b.name = "b";
  b.mass = mass;
  b.com = {0.3, 0, -1};
  m.bodies.push_back(b);
  finalize_model(m);
  return m;
}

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

class ReferenceModel : public ::testing::Test {
 protected:
  Model model = load_reference();
};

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

// the roller reactions, the drive and the centre load are in equilibrium, to 1e-9 relative
void expect_equilibrium(const Model& model, const Data& d) {
  for (int k = 0; k < model.n_axes(); ++k) {
    const Axis& axis = model.axes[k];
    const AxisLoads& out = d.axis[k];
    if (axis.rollers.empty() || axis.kind != AxisKind::linear) continue;
    Vector3 F = out.centre_load_W.force + out.drive * axis.direction;
    Vector3 M = out.centre_load_W.moment + axis.drive.p_OD.cross(out.drive * axis.direction);
    for (size_t i = 0; i < axis.rollers.size(); ++i) {
      const Roller& r = axis.rollers[i];
      Vector3 f = out.rollers[i].radial_N * r.radial;
      if (r.has_axial) f += out.rollers[i].axial_N * r.axial;
      F += f;
      M += r.p_OR.cross(f);
    }
    const double scale = out.centre_load_W.force.norm() + out.centre_load_W.moment.norm() / axis.guide.length_scale;
    EXPECT_LT(F.norm() + M.norm() / axis.guide.length_scale, 1e-9 * scale) << axis.name;
  }
}

TEST_F(ReferenceModel, EveryRollerSetIsInEquilibriumInEverySenseCase) {
  Data d(model);
  for (int mask = 0; mask < 81; ++mask) {
    State s = State::rest(model);
    int code = mask;
    for (int k = 0; k < 4; ++k, code /= 3) s.a[k] = (code % 3 - 1) * model.axes[k].a_max;
    s.q[2] = 0.6;
    s.q[1] = -1.0;
    evaluate_loads(model, s, d);
    expect_equilibrium(model, d);
    for (int k = 0; k < model.n_axes(); ++k) EXPECT_TRUE(d.axis[k].balanced);
  }
}

// A vertical slide on four cam followers pressing along X and two bilateral carriages along Y
// that also take an axial load along X: the rollers' unknowns are not (radial, axial) pairs
// throughout, which distribute_loads reads back by another path than the FP 4's.
TEST(Evaluate, MixedRollerLayoutIsInEquilibrium) {
  Model m = vertical_slide(40);
  Axis& z = m.axes[0];
  for (const double height : {-0.2, 0.2})
    for (const double side : {1.0, -1.0}) {
      Roller r;
      r.name = "C" + std::to_string(z.rollers.size());
      r.p_OR = {side * 0.05, 0, height};
      r.radial = {-side, 0, 0};  // pressing towards the slide
      z.rollers.push_back(r);
    }
  for (const double height : {-0.2, 0.2}) {
    Roller r;
    r.name = "K" + std::to_string(z.rollers.size());
    r.p_OR = {0.05, 0.04, height};
    r.radial = Vector3::UnitY();
    r.has_axial = true;
    r.axial = Vector3::UnitX();
    r.bilateral = true;
    z.rollers.push_back(r);
  }
  finalize_model(m);
  ASSERT_FALSE(m.axes[0].guide.every_roller_axial);
  Data d(m);
  for (const double a : {-2.0, 0.0, 2.0}) {
    State s = State::rest(m);
    s.a[0] = a;
    evaluate_loads(m, s, d);
    ASSERT_TRUE(d.axis[0].balanced);
    expect_equilibrium(m, d);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_GE(d.axis[0].rollers[i].radial_N, 0) << i;  // a cam follower only pushes
      EXPECT_EQ(d.axis[0].rollers[i].axial_N, 0) << i;   // and has no axial load
      EXPECT_EQ(d.axis[0].rollers[i].lift_off, d.axis[0].rollers[i].radial_N <= 1e-6) << i;
    }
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

TEST_F(ReferenceModel, DriveOffsetMovesMomentFromGuidesToDrive) {
  // paper notes 4.7: a vertical rack on the column axis (x_d = e) carries e * sum W, so the guide
  // moment M_Y drops by e * F_drive
  Model offset = model;
  offset.axes[2].drive.p_OD = {0.12, 0, 0};
  finalize_model(offset);
  State s = State::rest(model);
  Data d0(model), d1(offset);
  evaluate_loads(model, s, d0);
  evaluate_loads(offset, s, d1);
  EXPECT_NEAR(d1.axis[2].guide_load_W.moment.y(), d0.axis[2].guide_load_W.moment.y() - 0.12 * d0.axis[2].drive, 1e-9);
  expect_equilibrium(offset, d1);
}

TEST_F(ReferenceModel, SymmetricLayoutSharesACentredLoadEqually) {
  // gravity only, the carriage's axis-1 load with the column on the beam's middle (o = 0) and no
  // X eccentricity: T9..T12 share equally only when M_X = M_Y = 0, so check the identity directly
  Model sym = model;
  for (Body& b : sym.bodies) b.com.x() = 0, b.com.y() = 0;
  finalize_model(sym);
  Data d(sym);
  evaluate_loads(sym, State::rest(sym), d);
  const AxisLoads& x = d.axis[0];
  ASSERT_NEAR(x.centre_load_W.moment.head<2>().norm(), 0, 1e-9);
  for (const RollerLoad& r : x.rollers) EXPECT_NEAR(r.radial_N, -x.centre_load_W.force.z() / 4, 1e-9);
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
