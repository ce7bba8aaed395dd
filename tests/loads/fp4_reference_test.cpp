// The corrected method on the embedded FP 4 reference against the hand-derived closed forms of
// docs/theory.md (paper section 3.3 corrected, M = r x F written out term by term), at the paper's
// sense case: every axis accelerating in +, Z upwards, C at +eps4.
#include <gtest/gtest.h>

#include <cmath>

#include "gantry/io/scenario.hpp"
#include "gantry/loads/evaluate.hpp"

namespace gantry {
namespace {

struct Letters {
  double a = 1.95, b = 1.8, c = 1.6, d = 0.6, e = 0.12, i = 0.2, u = 0.1, f = 0.1, l = 0.4, r = 0.37, o = 1.6, w = 0.06,
         s = 0.08, j = 0.1, v = 0.15, k = 0.3, h = 0.05;
  double L3 = 0.5, B3 = 0.16, L2 = 0.45, B2 = 0.25, L1 = 4.0, B1 = 1.0;
};

class Fp4Reference : public ::testing::Test {
 protected:
  void SetUp() override {
    State s = State::rest(model);
    for (int k = 0; k < 4; ++k) s.a[k] = model.axes[k].a_max;
    evaluate_loads(model, s, data);
    for (int k = 0; k < 4; ++k) {
      X[k] = m[k] * aX, Y[k] = m[k] * aY, W[k] = m[k] * (g + aZ);
    }
    X[4] = m[4] * aX, Y[4] = m[4] * aY, G5 = m[4] * g;
    X[5] = m[5] * aX, G6 = m[5] * g;
    // axis 4 (paper 3.2 corrected, E6/E7): cylinder 80 kg R 0.1, block 0.45, fingers 2 (0.003 + 5 0.12^2),
    // annular flange 5 kg (0.08^2 + 0.025^2)/2
    const double J = 0.5 * 80 * 0.01 + 0.45 + 2 * (0.003 + 5 * 0.0144) + 0.5 * 5 * (0.0064 + 0.000625);
    Q4 = -J * eps4;
  }
  double sum(const double* v) const { return v[0] + v[1] + v[2] + v[3]; }
  double sum_z(const double* v, double minus) const {
    return v[0] * (L.a - minus) + v[1] * (L.b - minus) + v[2] * (L.c - minus) + v[3] * (L.d - minus);
  }

  Model model = load_reference();
  Data data{model};
  Letters L;
  const double m[6] = {80, 40, 25, 90, 150, 600};
  const double g = 9.81, aX = 4, aY = 4, aZ = 2.5, eps4 = 2 * M_PI / 0.3;
  double X[6]{}, Y[6]{}, W[4]{}, G5 = 0, G6 = 0, Q4 = 0;
};

void expect_wrench(const AxisLoads& out, const Vector3& F, const Vector3& M) {
  EXPECT_NEAR((out.centre_load_W.force - F).norm(), 0, 1e-9 * F.norm());
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.centre_load_W.moment[c], M[c], 1e-9 * M.norm()) << "component " << c;
}

TEST_F(Fp4Reference, O1MatchesClosedForm) {
  // docs/theory.md, O1: M_X = -(a Y1 + b Y2 + c Y3 + d Y4), M_Y = e sum W + sum z_k X_k, M_Z = -e sum Y + Q4
  const Vector3 F(-sum(X), -sum(Y), -sum(W));
  const Vector3 M(-sum_z(Y, 0), L.e * sum(W) + sum_z(X, 0), -L.e * sum(Y) + Q4);
  expect_wrench(data.axis[2], F, M);
  EXPECT_NEAR(data.axis[2].centre_load_W.moment.z(), -134.11, 0.01);  // paper notes 5: -134 N*m
}

TEST_F(Fp4Reference, O2MatchesClosedForm) {
  const Vector3 F(-(sum(X) + X[4]), -(sum(Y) + Y[4]), -(sum(W) + G5));
  const Vector3 M(-L.w * sum(W) + L.s * G5 - sum_z(Y, L.j) + L.v * Y[4],
                  (L.e + L.i) * sum(W) + sum_z(X, L.j) + L.u * G5 - L.v * X[4],
                  -(L.e + L.i) * sum(Y) - L.u * Y[4] + L.w * sum(X) - L.s * X[4] + Q4);
  expect_wrench(data.axis[1], F, M);
}

TEST_F(Fp4Reference, O3MatchesClosedForm) {
  const double kjv = L.k - L.j + L.v;
  const Vector3 F(-(sum(X) + X[4] + X[5]), -(sum(Y) + Y[4]), -(sum(W) + G5 + G6));
  const Vector3 M(
      -L.o * sum(W) - (L.o - L.w - L.s) * G5 - sum_z(Y, L.k) + kjv * Y[4],
      (L.e + L.l) * sum(W) + sum_z(X, L.k) + (L.l - L.f) * G5 - kjv * X[4] + (L.l - L.r) * G6 - (L.k - L.h) * X[5],
      -(L.e + L.l) * sum(Y) - (L.l - L.f) * Y[4] + L.o * sum(X) + (L.o - L.w - L.s) * X[4] + Q4);
  expect_wrench(data.axis[0], F, M);
}

TEST_F(Fp4Reference, DrivesTakeTheForceAlongEachAxis) {
  EXPECT_NEAR(data.axis[2].drive, sum(W), 1e-9);
  EXPECT_NEAR(data.axis[1].drive, sum(Y) + Y[4], 1e-9);
  EXPECT_NEAR(data.axis[0].drive, sum(X) + X[4] + X[5], 1e-9);
  EXPECT_NEAR(data.axis[0].per_drive, data.axis[0].drive / 2, 1e-12);
  EXPECT_NEAR(data.axis[3].drive, -Q4, 1e-9);
}

TEST_F(Fp4Reference, Axis3RollersMatchTheLevelStatics) {
  // docs/theory.md axis 3: R_top = -F_Y/2 + M_X/L3, R_bot = -F_Y/2 - M_X/L3; axial minimum norm
  const Wrench& w = data.axis[2].centre_load_W;
  const double top = -w.force.y() / 2 + w.moment.x() / L.L3, bot = -w.force.y() / 2 - w.moment.x() / L.L3;
  const auto& r = data.axis[2].rollers;
  EXPECT_NEAR(r[0].radial_N, std::max(0.0, top), 1e-8);
  EXPECT_NEAR(r[1].radial_N, std::max(0.0, -top), 1e-8);
  EXPECT_NEAR(r[2].radial_N, std::max(0.0, -bot), 1e-8);
  EXPECT_NEAR(r[3].radial_N, std::max(0.0, bot), 1e-8);
  EXPECT_NEAR(r[3].radial_N, 3046.0, 0.1);  // paper notes 4.6: 3046 N on T4
  const double zs[4] = {L.L3 / 2, L.L3 / 2, -L.L3 / 2, -L.L3 / 2}, ys[4] = {-L.B3 / 2, L.B3 / 2, L.B3 / 2, -L.B3 / 2};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(r[i].axial_N,
                -w.force.x() / 4 - w.moment.y() * zs[i] / (L.L3 * L.L3) + w.moment.z() * ys[i] / (L.B3 * L.B3), 1e-8);
  EXPECT_TRUE(r[0].lift_off);
  EXPECT_FALSE(r[3].lift_off);
}

TEST_F(Fp4Reference, Axis2RollersMatchTheColumnStatics) {
  const Wrench& w = data.axis[1].centre_load_W;
  const double left = -w.force.z() / 2 + w.moment.x() / L.L2, right = -w.force.z() / 2 - w.moment.x() / L.L2;
  const auto& r = data.axis[1].rollers;
  EXPECT_NEAR(r[0].radial_N, std::max(0.0, left), 1e-8);    // T5
  EXPECT_NEAR(r[1].radial_N, std::max(0.0, right), 1e-8);   // T6
  EXPECT_NEAR(r[2].radial_N, std::max(0.0, -right), 1e-8);  // T7
  EXPECT_NEAR(r[3].radial_N, std::max(0.0, -left), 1e-8);   // T8
  EXPECT_NEAR(r[1].radial_N, 4759.6, 0.1);                  // paper notes 4.6: 4760 N on T6
}

TEST_F(Fp4Reference, Axis1RollersMatchTheFourSupportFormula) {
  const Wrench& w = data.axis[0].centre_load_W;
  const double xs[4] = {L.B1 / 2, -L.B1 / 2, -L.B1 / 2, L.B1 / 2}, ys[4] = {-L.L1 / 2, -L.L1 / 2, L.L1 / 2, L.L1 / 2};
  for (int i = 0; i < 4; ++i) {
    const auto& r = data.axis[0].rollers[i];
    EXPECT_NEAR(r.radial_N,
                -w.force.z() / 4 - w.moment.x() * ys[i] / (L.L1 * L.L1) + w.moment.y() * xs[i] / (L.B1 * L.B1), 1e-8);
    EXPECT_NEAR(r.axial_N, -w.force.y() / 4 - w.moment.z() * xs[i] / (L.B1 * L.B1), 1e-8);
  }
  EXPECT_NEAR(data.axis[0].rollers[3].radial_N, 4668.4, 0.1);  // paper notes 4.6: 4668 N on T12
}

TEST_F(Fp4Reference, FrictionIsMuTimesTheRadialLoads) {
  for (int k = 0; k < 3; ++k) {
    double total = 0;
    for (const RollerLoad& r : data.axis[k].rollers) total += r.radial_N;
    EXPECT_NEAR(data.axis[k].friction_N, 0.01 * total, 1e-9);
  }
  EXPECT_NEAR(data.axis[0].friction_N, 102.5, 0.05);  // paper notes 6: 102.5, 51.5, 51.5 N
  EXPECT_NEAR(data.axis[1].friction_N, 51.5, 0.05);
  EXPECT_NEAR(data.axis[2].friction_N, 51.5, 0.05);
}

}  // namespace
}  // namespace gantry
