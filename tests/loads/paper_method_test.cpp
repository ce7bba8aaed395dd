// The paper method (printed formulas of Nicolescu & Coman, sections 3.2 to 3.4) checked against an
// independent hand calculation of the FP 4 default data set (paper notes section 7) and against
// properties that hold for any input.
//
// The expected numbers were worked out by hand from the printed formulas (arithmetic in the
// comments; checked with exact fractions in a python3 one-off), not by running paper_loads.
#include "gantry/loads/paper_method.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gantry/core/error.hpp"

namespace gantry {
namespace {

// 1e-9 relative, with a tiny absolute floor for expected zeros
#define EXPECT_REL(actual, expected) EXPECT_NEAR((actual), (expected), 1e-9 * std::abs(expected) + 1e-12)

constexpr double kPi = 3.14159265358979323846;

// Paper notes section 7: the default FP 4 data set (letters given in mm, used in m: E16).
PaperInput fp4_input() {
  PaperInput in;
  PaperScheme& s = in.letters;
  s.a = 1.950, s.b = 1.800, s.c = 1.600, s.d = 0.600;
  s.e = 0.120, s.i = 0.200, s.u = 0.100, s.f = 0.100, s.l = 0.400, s.r = 0.370;
  s.o = 1.600, s.w = 0.060, s.s = 0.080, s.n = 0, s.p = 0;
  s.j = 0.100, s.v = 0.150, s.k = 0.300, s.h = 0.050;
  s.L3 = 0.500, s.B3 = 0.160, s.L2 = 0.450, s.B2 = 0.250, s.L1 = 4.000, s.B1 = 1.000;
  in.m = {80, 40, 25, 90, 150, 600};
  in.g = 9.81;
  in.mu = 0.01;
  in.a_X = 4, in.a_Y = 4, in.a_Z = 2.5;
  in.eps4 = 2 * kPi / 0.3;  // omega4 = 2 pi rad/s reached in 0.3 s
  in.J_object = 0.4;        // 80 kg, R = 0.1 m: 80 * 0.01 / 2
  in.J_effector = 0.45 + 2 * 0.075;
  in.J_flange = 5 * 0.08 * 0.08;  // thin ring m R^2 (E6 kept)
  return in;
}

// Hand calculation, body loads [N]:
//   F_ikX = 4 m_k        = 320, 160, 100, 360, 600, 2400
//   F_ikY = 4 m_k        = 320, 160, 100, 360, 600
//   F_ikZ = 2.5 m_k      = 200, 100, 62.5, 225
//   G_k   = 9.81 m_k     = 784.8, 392.4, 245.25, 882.9, 1471.5, 5886
//   W_k = F_ikZ + G_k    = 984.8, 492.4, 307.75, 1107.9;  SW = sum W_1..4 = 2892.85
//   sum F_ikX (1..4) = sum F_ikY (1..4) = 940

TEST(PaperMethodFp4, ReducedLoadsAtO1) {
  const PaperResult r = paper_loads(fp4_input());
  EXPECT_REL(r.O1.force.x(), -940.0);
  EXPECT_REL(r.O1.force.y(), -940.0);
  EXPECT_REL(r.O1.force.z(), -2892.85);
  // -(320*1.95 + 160*1.8 + 100*1.6 + 360*0.6) = -(624 + 288 + 160 + 216)
  EXPECT_REL(r.O1.moment.x(), -1288.0);
  // 2892.85*0.12 + 1288 = 347.142 + 1288
  EXPECT_REL(r.O1.moment.y(), 1635.142);
  // -940*0.12
  EXPECT_REL(r.O1.moment.z(), -112.8);
}

TEST(PaperMethodFp4, ReducedLoadsAtO2) {
  const PaperResult r = paper_loads(fp4_input());
  EXPECT_REL(r.O2.force.x(), -1540.0);   // -(940 + 600)
  EXPECT_REL(r.O2.force.y(), -1540.0);   // -(940 + 600)
  EXPECT_REL(r.O2.force.z(), -4364.35);  // -(2892.85 + 1471.5)
  // sum F_ikY (z_k - j) = 320*1.85 + 160*1.7 + 100*1.5 + 360*0.5 = 592 + 272 + 150 + 180 = 1194
  // -2892.85*0.06 + 1471.5*0.08 + 600*0.15 - 1194 = -173.571 + 117.72 + 90 - 1194
  EXPECT_REL(r.O2.moment.x(), -1159.851);
  // 2892.85*0.32 + 1194 (same levers for F_ikX, E24) + 1471.5*0.1 - 360*0.15 (-F_i4X v, E25 kept)
  //   = 925.712 + 1194 + 147.15 - 54
  EXPECT_REL(r.O2.moment.y(), 2212.862);
  // -940*0.32 - 600*0.1 + 600*0.08 (+F_i5X s, E27 kept) = -300.8 - 60 + 48
  EXPECT_REL(r.O2.moment.z(), -312.8);
}

TEST(PaperMethodFp4, ReducedLoadsAtO3) {
  const PaperResult r = paper_loads(fp4_input());
  EXPECT_REL(r.O3.force.x(), -3940.0);    // -(1540 + 2400)
  EXPECT_REL(r.O3.force.y(), -1540.0);    // beam has no Y inertia
  EXPECT_REL(r.O3.force.z(), -10250.35);  // -(4364.35 + 5886)
  // -2892.85*1.6 - 1471.5*(1.6 - 0.06) - 1288 = -4628.56 - 2266.11 - 1288
  EXPECT_REL(r.O3.moment.x(), -8182.67);
  // 2892.85*0.52 - 320*1.95 + 160*1.8 + 100*1.6 + 360*0.6 + 1471.5*(0.4 - 0.1)
  //   = 1504.282 - 624 + 288 + 160 + 216 + 441.45
  EXPECT_REL(r.O3.moment.y(), 1985.732);
  // 1540*1.6 - 940*0.52 - 600*0.3 + 600*1.54 = 2464 - 488.8 - 180 + 924
  EXPECT_REL(r.O3.moment.z(), 2719.2);
}

// Axis 3 with |F_X| = 940, |F_Y| = 940, |M_x| = 1288, |M_y| = 1635.142, |M_z| = 112.8:
//   T2T4 = sqrt(0.5^2 + 0.16^2) = sqrt(0.2756) = 0.524976189936...
//   FMx = 1288/T2T4 = 2453.44460318546;  FMy = 1635.142/1.0 = 1635.142;  FMz = 112.8/1.0 = 112.8
//   FMx cos1 = 1288*0.5/0.2756 = 2336.71988...;  FMx sin1 = 1288*0.16/0.2756 = 747.750362...
TEST(PaperMethodFp4, Axis3Rollers) {
  const PaperResult r = paper_loads(fp4_input());
  const auto& t = r.axis3;
  EXPECT_REL(t[0].radial, 470.0);    // 940/2
  EXPECT_REL(t[0].axial, 1757.342);  // 235 + 1635.142 - 112.8
  EXPECT_REL(t[1].radial, 2453.444603185459);
  EXPECT_REL(t[1].axial, 1982.942);  // 235 + 1635.142 + 112.8
  EXPECT_EQ(t[2].radial, 0.0);
  EXPECT_REL(t[2].axial, -1287.342);  // 235 - 1635.142 + 112.8
  // sqrt((470 - 2336.71988)^2 + 747.750362^2)
  EXPECT_REL(t[3].radial, 2010.9136555415655);
  EXPECT_REL(t[3].axial, -1512.942);  // 235 - 1635.142 - 112.8
}

// Axis 2 with |F_X| = 1540, |F_Z| = 4364.35, |M_x| = 1159.851, |M_y| = 2212.862, |M_z| = 312.8:
//   T6T8 = sqrt(0.45^2 + 0.25^2) = sqrt(0.265) = 0.514781507049...
//   FMx = 1159.851/T6T8 = 2253.093757481871;  FMy = 2212.862/0.5 = 4425.724;
//   FMz = 312.8/0.9 = 347.5555...;  FMx cos2 = 1159.851*0.25/0.265 = 1094.19905660377;
//   FMx sin2 = 1159.851*0.45/0.265 = 1969.55830188679
TEST(PaperMethodFp4, Axis2Rollers) {
  const PaperResult r = paper_loads(fp4_input());
  const auto& t = r.axis2;
  EXPECT_REL(t[0].radial, 2182.175);                       // 4364.35/2
  EXPECT_REL(t[0].axial, 385.0 + 4425.724 - 312.8 / 0.9);  // 4463.168444...
  // sqrt(1094.19905660377^2 + (2182.175 - 1969.55830188679)^2)
  EXPECT_REL(t[1].radial, 1114.6647190026029);
  EXPECT_REL(t[1].axial, 385.0 + 4425.724 + 312.8 / 0.9);  // 5158.279555...
  EXPECT_EQ(t[2].radial, 0.0);
  EXPECT_REL(t[2].axial, 385.0 - 4425.724 + 312.8 / 0.9);  // -3693.168444...
  EXPECT_REL(t[3].radial, 2253.093757481871);
  EXPECT_REL(t[3].axial, 385.0 - 4425.724 - 312.8 / 0.9);  // -4388.279555...
}

TEST(PaperMethodFp4, RollerNames) {
  const PaperResult r = paper_loads(fp4_input());
  const char* names[] = {"T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8"};
  for (int q = 0; q < 4; ++q) {
    EXPECT_EQ(r.axis3[static_cast<size_t>(q)].name, names[q]);
    EXPECT_EQ(r.axis2[static_cast<size_t>(q)].name, names[q + 4]);
  }
}

TEST(PaperMethodFp4, FrictionAndDrives) {
  const PaperResult r = paper_loads(fp4_input());
  // mu g = 0.0981 N/kg
  EXPECT_REL(r.friction_Z, 20.601);   // (80 + 40 + 90)*0.0981, m3 omitted (E13)
  EXPECT_REL(r.friction_Y, 37.7685);  // (80 + 40 + 25 + 90 + 150)*0.0981 = 385*0.0981
  EXPECT_REL(r.friction_X, 96.6285);  // 985*0.0981
  EXPECT_REL(r.drive_Z, 2913.451);    // 2892.85 + 20.601
  EXPECT_REL(r.drive_Y, 1577.7685);   // 1540 + 37.7685
  EXPECT_REL(r.drive_X, 4036.6285);   // 3940 + 96.6285
}

TEST(PaperMethodFp4, Axis4Torque) {
  // (0.4 + 0.6 + 0.032) * 2 pi / 0.3 = 1.032 * 20.943951023932 = 21.6141574566978 (notes: 21.61)
  EXPECT_REL(paper_loads(fp4_input()).Mz4, 21.61415745669778);
}

// ---- properties -------------------------------------------------------------------------------

// Every output that is a load, flattened, for scaling comparisons.
std::vector<double> load_values(const PaperResult& r) {
  std::vector<double> v;
  for (const Wrench* w : {&r.O1, &r.O2, &r.O3}) {
    for (int q = 0; q < 3; ++q) v.push_back(w->force[q]);
    for (int q = 0; q < 3; ++q) v.push_back(w->moment[q]);
  }
  for (const auto* set : {&r.axis3, &r.axis2}) {
    for (const PaperRoller& t : *set) {
      v.push_back(t.radial);
      v.push_back(t.axial);
    }
  }
  for (double x : {r.friction_Z, r.friction_Y, r.friction_X, r.drive_Z, r.drive_Y, r.drive_X}) v.push_back(x);
  return v;
}

void expect_scaled(const PaperResult& base, const PaperResult& scaled, double factor) {
  const std::vector<double> a = load_values(base);
  const std::vector<double> b = load_values(scaled);
  ASSERT_EQ(a.size(), b.size());
  for (size_t q = 0; q < a.size(); ++q) {
    SCOPED_TRACE(q);
    EXPECT_NEAR(b[q], factor * a[q], 1e-12 * (std::abs(factor * a[q]) + 1e3));
  }
}

// Every load is m times an acceleration; |.| and the root-sum-squares of the rollers are
// positively homogeneous, so the rollers scale too.
TEST(PaperMethodProperties, LoadsScaleLinearlyWithMasses) {
  PaperInput in = fp4_input();
  const PaperResult base = paper_loads(in);
  for (double& m : in.m) m *= 2.5;
  const PaperResult scaled = paper_loads(in);
  expect_scaled(base, scaled, 2.5);
  EXPECT_EQ(scaled.Mz4, base.Mz4);  // the inertias are separate inputs
}

TEST(PaperMethodProperties, LoadsScaleLinearlyWithAccelerationsAtZeroGravity) {
  PaperInput in = fp4_input();
  in.g = 0;
  const PaperResult base = paper_loads(in);
  EXPECT_EQ(base.friction_X, 0.0);  // mu m g
  in.a_X *= 3, in.a_Y *= 3, in.a_Z *= 3, in.eps4 *= 3;
  const PaperResult scaled = paper_loads(in);
  expect_scaled(base, scaled, 3.0);
  EXPECT_REL(scaled.Mz4, 3 * base.Mz4);
}

// The reduced loads are linear in (g, a_X, a_Y, a_Z) jointly: the sum of the four single-source
// cases (the paper's "joint by joint, then simultaneous" rule of section 3.1).
TEST(PaperMethodProperties, ReducedLoadsSuperposeOverSources) {
  const PaperInput all = fp4_input();
  PaperInput none = all;
  none.g = 0, none.a_X = 0, none.a_Y = 0, none.a_Z = 0;
  PaperInput gx = none, ax = none, ay = none, az = none;
  gx.g = all.g, ax.a_X = all.a_X, ay.a_Y = all.a_Y, az.a_Z = all.a_Z;
  const PaperResult r = paper_loads(all);
  const PaperResult parts[] = {paper_loads(gx), paper_loads(ax), paper_loads(ay), paper_loads(az)};
  const Wrench PaperResult::*centres[] = {&PaperResult::O1, &PaperResult::O2, &PaperResult::O3};
  for (const auto centre : centres) {
    Wrench sum;
    for (const PaperResult& p : parts) sum += p.*centre;
    for (int q = 0; q < 3; ++q) {
      EXPECT_NEAR((r.*centre).force[q], sum.force[q], 1e-9 * (1 + std::abs(sum.force[q])));
      EXPECT_NEAR((r.*centre).moment[q], sum.moment[q], 1e-9 * (1 + std::abs(sum.moment[q])));
    }
  }
}

// At rest only gravity acts: no horizontal forces, and the printed gravity levers remain.
TEST(PaperMethodProperties, GravityOnly) {
  PaperInput in = fp4_input();
  in.a_X = 0, in.a_Y = 0, in.a_Z = 0;
  const PaperResult r = paper_loads(in);
  const double G14 = 235 * 9.81;  // (80 + 40 + 25 + 90) kg
  const double G5 = 150 * 9.81;
  const double G6 = 600 * 9.81;
  EXPECT_EQ(r.O1.force.x(), 0.0);
  EXPECT_EQ(r.O1.force.y(), 0.0);
  EXPECT_REL(r.O1.force.z(), -G14);
  EXPECT_EQ(r.O1.moment.x(), 0.0);
  EXPECT_REL(r.O1.moment.y(), G14 * 0.12);
  EXPECT_EQ(r.O1.moment.z(), 0.0);
  EXPECT_REL(r.O2.moment.x(), -G14 * 0.06 + G5 * 0.08);
  EXPECT_REL(r.O2.moment.y(), G14 * 0.32 + G5 * 0.1);
  EXPECT_EQ(r.O2.moment.z(), 0.0);
  EXPECT_REL(r.O3.force.z(), -(G14 + G5 + G6));
  EXPECT_REL(r.O3.moment.x(), -G14 * 1.6 - G5 * 1.54);
  EXPECT_REL(r.O3.moment.y(), G14 * 0.52 + G5 * 0.3);  // no beam term (E37 kept)
  EXPECT_EQ(r.O3.moment.z(), 0.0);
  // axis 3 then carries only the M_y couple: +-|M_y|/(2 L3) on the rows
  EXPECT_EQ(r.axis3[0].radial, 0.0);
  EXPECT_REL(r.axis3[0].axial, G14 * 0.12 / 1.0);
  EXPECT_REL(r.axis3[3].axial, -G14 * 0.12 / 1.0);
}

// The +FMy/-FMz sign patterns cancel, so the axial loads of each set add up to |F_X|, and the
// diagonal pair carries |M_x| over the diagonal.
TEST(PaperMethodProperties, RollerSumsAndDiagonalPair) {
  PaperInput in = fp4_input();
  for (int variant = 0; variant < 2; ++variant) {
    if (variant == 1) {  // an unrelated data set
      in.m = {12, 7, 3, 20, 55, 140};
      in.a_X = 1.5, in.a_Y = 0.7, in.a_Z = 3.2;
      in.letters.L3 = 0.31, in.letters.B3 = 0.05, in.letters.L2 = 0.6, in.letters.B2 = 0.12;
    }
    SCOPED_TRACE(variant);
    const PaperResult r = paper_loads(in);
    double ax3 = 0, ax2 = 0;
    for (int q = 0; q < 4; ++q) {
      ax3 += r.axis3[static_cast<size_t>(q)].axial;
      ax2 += r.axis2[static_cast<size_t>(q)].axial;
    }
    EXPECT_REL(ax3, std::abs(r.O1.force.x()));
    EXPECT_REL(ax2, std::abs(r.O2.force.x()));
    const PaperScheme& s = in.letters;
    EXPECT_REL(r.axis3[1].radial, std::abs(r.O1.moment.x()) / std::sqrt(s.L3 * s.L3 + s.B3 * s.B3));
    EXPECT_REL(r.axis2[3].radial, std::abs(r.O2.moment.x()) / std::sqrt(s.L2 * s.L2 + s.B2 * s.B2));
    EXPECT_REL(r.axis3[0].radial, std::abs(r.O1.force.y()) / 2);
    EXPECT_REL(r.axis2[0].radial, std::abs(r.O2.force.z()) / 2);
    EXPECT_EQ(r.axis3[2].radial, 0.0);
    EXPECT_EQ(r.axis2[2].radial, 0.0);
  }
}

// The printed formulas never use n, p (E20), k (E18), h, r (E19), L1, B1 (axis 1 is not given).
TEST(PaperMethodProperties, UnusedLettersDoNotMatter) {
  const PaperResult base = paper_loads(fp4_input());
  PaperInput in = fp4_input();
  in.letters.n = 0.3, in.letters.p = -0.2, in.letters.k = 1.1, in.letters.h = 0.9, in.letters.r = 0.05;
  in.letters.L1 = 2.0, in.letters.B1 = 0.3;
  expect_scaled(base, paper_loads(in), 1.0);
}

// f is taken as given, not derived as i - u (E21): it moves only the (l - f) levers of O3.
TEST(PaperMethodProperties, LetterFEntersOnlyO3) {
  const PaperResult base = paper_loads(fp4_input());
  PaperInput in = fp4_input();
  in.letters.f += 0.05;
  const PaperResult r = paper_loads(in);
  EXPECT_REL(r.O3.moment.y(), base.O3.moment.y() - 1471.5 * 0.05);  // G5 (l - f)
  EXPECT_REL(r.O3.moment.z(), base.O3.moment.z() + 600 * 0.05);     // -F_i5Y (l - f)
  EXPECT_EQ(r.O2.moment.y(), base.O2.moment.y());
}

// One body at a time, to pin the printed terms that the corrected method changes.
PaperInput single_body(int k, double a_X, double a_Y, double g) {
  PaperInput in = fp4_input();
  in.m = {0, 0, 0, 0, 0, 0};
  in.m[static_cast<size_t>(k - 1)] = 1;
  in.a_X = a_X, in.a_Y = a_Y, in.a_Z = 0, in.g = g;
  return in;
}

TEST(PaperMethodPrintedTerms, VerticalElementXInertia) {
  // F_i4X = 1 N (E11): M_Y_O1 = d, M_Y_O2 = (d - j) - v (E25 kept), M_Y_O3 = d
  const PaperResult r = paper_loads(single_body(4, 1, 0, 0));
  EXPECT_REL(r.O1.force.x(), -1.0);
  EXPECT_REL(r.O1.moment.y(), 0.6);
  EXPECT_REL(r.O2.moment.y(), 0.5 - 0.15);
  EXPECT_REL(r.O3.moment.y(), 0.6);
  EXPECT_EQ(r.O2.moment.z(), 0.0);  // no w F_ikX term (E26 kept)
}

TEST(PaperMethodPrintedTerms, ObjectXInertiaAtO3) {
  // F_i1X = 1 N: M_Y_O1 = +a, M_Y_O2 = a - j, M_Y_O3 = -a (E34 kept)
  const PaperResult r = paper_loads(single_body(1, 1, 0, 0));
  EXPECT_REL(r.O1.moment.y(), 1.95);
  EXPECT_REL(r.O2.moment.y(), 1.85);
  EXPECT_REL(r.O3.moment.y(), -1.95);
  EXPECT_REL(r.O3.moment.z(), 1.6);  // F_i1X o
}

TEST(PaperMethodPrintedTerms, CarriageXInertia) {
  // F_i5X = 1 N: M_Z_O2 = +s (E27 kept), M_Z_O3 = o + (o - w) (E39, E40 kept), no M_Y (E25, E36)
  const PaperResult r = paper_loads(single_body(5, 1, 0, 0));
  EXPECT_REL(r.O2.moment.z(), 0.08);
  EXPECT_REL(r.O3.moment.z(), 1.6 + 1.54);
  EXPECT_EQ(r.O2.moment.y(), 0.0);
  EXPECT_EQ(r.O3.moment.y(), 0.0);
  EXPECT_EQ(r.O1.force.x(), 0.0);  // the carriage is not below O1
}

TEST(PaperMethodPrintedTerms, CarriageYInertiaAndWeight) {
  // F_i5Y = 1 N: M_X_O2 = +v, M_Z_O2 = -u, M_X_O3 = 0 (E33 kept), M_Z_O3 = -(l - f)
  const PaperResult y = paper_loads(single_body(5, 0, 1, 0));
  EXPECT_REL(y.O2.moment.x(), 0.15);
  EXPECT_REL(y.O2.moment.z(), -0.1);
  EXPECT_EQ(y.O3.moment.x(), 0.0);
  EXPECT_REL(y.O3.moment.z(), -0.3);
  // G5 = 1 N: M_X_O2 = +s, M_Y_O2 = +u, M_X_O3 = -(o - w) (E31 kept), M_Y_O3 = l - f
  const PaperResult w = paper_loads(single_body(5, 0, 0, 1));
  EXPECT_REL(w.O2.force.z(), -1.0);
  EXPECT_REL(w.O2.moment.x(), 0.08);
  EXPECT_REL(w.O2.moment.y(), 0.1);
  EXPECT_REL(w.O3.moment.x(), -1.54);
  EXPECT_REL(w.O3.moment.y(), 0.3);
}

TEST(PaperMethodPrintedTerms, BeamOnlyInO3Forces) {
  // the beam's weight and X inertia have no printed moment (E37 kept)
  const PaperResult r = paper_loads(single_body(6, 1, 1, 1));
  EXPECT_REL(r.O3.force.x(), -1.0);
  EXPECT_EQ(r.O3.force.y(), 0.0);  // the beam does not move in Y
  EXPECT_REL(r.O3.force.z(), -1.0);
  for (int q = 0; q < 3; ++q) EXPECT_EQ(r.O3.moment[q], 0.0);
  EXPECT_EQ(r.O2.force.norm(), 0.0);
}

TEST(PaperMethodProperties, FrictionZOmitsOrientationSystem) {
  const PaperResult base = paper_loads(fp4_input());
  PaperInput in = fp4_input();
  in.m[2] += 10;  // orientation system
  const PaperResult r = paper_loads(in);
  EXPECT_EQ(r.friction_Z, base.friction_Z);  // literal extraction (E13)
  EXPECT_REL(r.friction_Y, base.friction_Y + 10 * 0.0981);
  EXPECT_REL(r.friction_X, base.friction_X + 10 * 0.0981);
}

TEST(PaperMethodProperties, Axis4TorqueIsLinearInEachInertia) {
  PaperInput in = fp4_input();
  in.eps4 = 10;
  in.J_object = 1, in.J_effector = 0, in.J_flange = 0;
  EXPECT_REL(paper_loads(in).Mz4, 10.0);
  in.J_object = 0, in.J_effector = 0, in.J_flange = 0.5;
  EXPECT_REL(paper_loads(in).Mz4, 5.0);
  in.eps4 = 0;
  EXPECT_EQ(paper_loads(in).Mz4, 0.0);
}

TEST(PaperMethodPreconditions, RejectsBrokenInput) {
  PaperInput in = fp4_input();
  in.letters.L3 = 0;
  EXPECT_THROW(paper_loads(in), PreconditionError);
  in = fp4_input();
  in.letters.B2 = -0.1;
  EXPECT_THROW(paper_loads(in), PreconditionError);
  in = fp4_input();
  in.m[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(paper_loads(in), PreconditionError);
  in = fp4_input();
  in.a_Y = -4;  // magnitudes only
  EXPECT_THROW(paper_loads(in), PreconditionError);
  in = fp4_input();
  in.letters.s = -0.08;  // a signed letter is accepted (the other reading of E23)
  EXPECT_NO_THROW(paper_loads(in));
}

}  // namespace
}  // namespace gantry
