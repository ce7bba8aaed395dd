// The seed paper's printed load formulas (Nicolescu & Coman, GUDEL FP 4, sections 3.2 to 3.4),
// evaluated as printed. Only the extraction fixes of the paper notes are applied; each is named by
// its erratum number (E..) where it is used. Every substantive erratum is deliberately kept: this
// is the reference the corrected method is compared against, not a second corrected method.
#include "gantry/loads/paper_method.hpp"

#include <cmath>
#include <string>

#include "gantry/core/error.hpp"

namespace gantry {

namespace {

// Index k = 1..6 as in the paper (1 object, 2 effector, 3 orientation system, 4 vertical element,
// 5 carriage, 6 beam); element 0 is unused, so every formula below reads like the printed one.
using PerBody = std::array<double, 7>;

// The body loads of section 3.3, as magnitudes (the paper's single sense case).
struct BodyLoads {
  PerBody G{};   // G_k = m_k g, k = 1..6
  PerBody FX{};  // F_ikX = m_k a_X, k = 1..6 (F_i4X is missing from the printed list: E11)
  PerBody FY{};  // F_ikY = m_k a_Y, k = 1..5 (the beam does not move in Y)
  PerBody FZ{};  // F_ikZ = m_k a_Z, k = 1..4 (carriage and beam do not move in Z)
};

double sum(const PerBody& v, int first, int last) {
  double total = 0;
  for (int k = first; k <= last; ++k) total += v[static_cast<size_t>(k)];
  return total;
}

// The inputs the printed formulas divide by or take magnitudes of; a broken one would give
// silent inf/NaN loads.
void check_input(const PaperInput& in) {
  const PaperScheme& geo = in.letters;
  for (double m : in.m) GANTRY_THROW_UNLESS(std::isfinite(m) && m >= 0, "masses must be finite and >= 0 [kg]");
  for (double x : {in.g, in.mu, in.a_X, in.a_Y, in.a_Z, in.eps4, in.J_object, in.J_effector, in.J_flange}) {
    GANTRY_THROW_UNLESS(std::isfinite(x) && x >= 0,
                        "g, mu, accelerations, eps4 and inertias are magnitudes: finite and >= 0");
  }
  // letters may carry a sign (e.g. s entered negative to test the other reading of E23)
  const double letters[] = {geo.a, geo.b, geo.c, geo.d, geo.e, geo.f, geo.h, geo.i, geo.j, geo.k,
                            geo.l, geo.r, geo.n, geo.o, geo.p, geo.u, geo.v, geo.s, geo.w};
  const double pitches[] = {geo.L1, geo.L2, geo.L3, geo.B1, geo.B2, geo.B3};
  for (double x : letters) GANTRY_THROW_UNLESS(std::isfinite(x), "scheme distances must be finite [m]");
  for (double x : pitches) GANTRY_THROW_UNLESS(std::isfinite(x), "roller pitches must be finite [m]");
  GANTRY_THROW_UNLESS(geo.L3 > 0 && geo.L2 > 0 && geo.B2 > 0, "roller pitches L3, L2, B2 must be > 0 [m]");
  GANTRY_THROW_UNLESS(geo.B3 >= 0, "roller pitch B3 must be >= 0 [m]");
}

// Section 3.3: G_i = m_i g and F_i^j = m_i a_Tj, with the axes that carry each body.
BodyLoads body_loads(const PaperInput& in) {
  BodyLoads b;
  for (int k = 1; k <= 6; ++k) {
    const double m = in.m[static_cast<size_t>(k - 1)];
    const auto u = static_cast<size_t>(k);
    b.G[u] = m * in.g;
    b.FX[u] = m * in.a_X;                 // all bodies ride on axis 1 (incl. F_i4X, E11)
    b.FY[u] = k <= 5 ? m * in.a_Y : 0.0;  // axis 2 carries bodies 1..5
    b.FZ[u] = k <= 4 ? m * in.a_Z : 0.0;  // axis 3 carries bodies 1..4
  }
  return b;
}

Wrench make_wrench(double F_X, double F_Y, double F_Z, double M_X, double M_Y, double M_Z) {
  return {Vector3(F_X, F_Y, F_Z), Vector3(M_X, M_Y, M_Z)};
}

// Section 3.3, block "O_1 calculus center for Z axis". The notes find no algebraic error in it
// (only the axis-4 reaction is missing, E9, and that is kept out here).
Wrench reduced_O1(const PaperScheme& geo, const BodyLoads& b) {
  const PerBody& FX = b.FX;
  const PerBody& FY = b.FY;
  const double W14 = sum(b.FZ, 1, 4) + sum(b.G, 1, 4);  // sum of (F_ikZ + G_k), k = 1..4
  const double F_X = -sum(FX, 1, 4);
  const double F_Y = -sum(FY, 1, 4);
  const double F_Z = -W14;
  const double M_X = -FY[1] * geo.a - FY[2] * geo.b - FY[3] * geo.c - FY[4] * geo.d;
  const double M_Y = W14 * geo.e + FX[1] * geo.a + FX[2] * geo.b + FX[3] * geo.c + FX[4] * geo.d;
  const double M_Z = -sum(FY, 1, 4) * geo.e;
  return make_wrench(F_X, F_Y, F_Z, M_X, M_Y, M_Z);
}

// Section 3.3, block "O_2 calculus center for Y axis".
Wrench reduced_O2(const PaperScheme& geo, const BodyLoads& b) {
  const PerBody& G = b.G;
  const PerBody& FX = b.FX;
  const PerBody& FY = b.FY;
  const double W14 = sum(b.FZ, 1, 4) + sum(G, 1, 4);
  const double F_X = -sum(FX, 1, 5);
  const double F_Y = -sum(FY, 1, 5);
  const double F_Z = -(W14 + G[5]);  // no F_i5Z: the carriage does not move in Z
  const double M_X =
      -W14 * geo.w + G[5] * geo.s + FY[5] * geo.v -
      (FY[1] * (geo.a - geo.j) + FY[2] * (geo.b - geo.j) + FY[3] * (geo.c - geo.j) + FY[4] * (geo.d - geo.j));
  // printed "F_i1X·(e+i) + F_ (a−j)" is a line-break garble of F_i1X·(a−j) (E24); the closing
  // −F_i4X·v is kept as printed although v is the height of C5 (E25: should be F_i5X)
  const double M_Y = W14 * (geo.e + geo.i) + FX[1] * (geo.a - geo.j) + FX[2] * (geo.b - geo.j) +
                     FX[3] * (geo.c - geo.j) + FX[4] * (geo.d - geo.j) + G[5] * geo.u - FX[4] * geo.v;
  // kept as printed: the w·ΣF_ikX term is missing (E26) and +F_i5X·s has the sign opposite to the
  // +G5·s of M_X (E27)
  const double M_Z = -sum(FY, 1, 4) * (geo.e + geo.i) - FY[5] * geo.u + FX[5] * geo.s;
  return make_wrench(F_X, F_Y, F_Z, M_X, M_Y, M_Z);
}

// Section 3.3, block printed as "acting in O_1 calculus center for X axis" with moment labels
// M_Y_O2, M_Z_O2: it is the O3 block (E29, E30). The letters k, h, r are unused, as printed
// (E18, E19).
Wrench reduced_O3(const PaperScheme& geo, const BodyLoads& b) {
  const PerBody& G = b.G;
  const PerBody& FX = b.FX;
  const PerBody& FY = b.FY;
  const double W14 = sum(b.FZ, 1, 4) + sum(G, 1, 4);
  const double F_X = -sum(FX, 1, 6);
  const double F_Y = -sum(FY, 1, 5);
  const double F_Z = -(W14 + G[5] + G[6]);
  // kept as printed: G5 at (o−w) drops s (E31), the levers ignore k (E32), no F_i5Y term (E33)
  const double M_X =
      -W14 * geo.o - G[5] * (geo.o - geo.w) - (FY[1] * geo.a + FY[2] * geo.b + FY[3] * geo.c + FY[4] * geo.d);
  // the stray "·" and "+ +" are read as [Σ(F_ikZ + G_k)]·(e+l) (E38); kept as printed: −F_i1X·a
  // (E34), no k (E35), no carriage X-inertia (E36), no beam terms (E37)
  const double M_Y =
      W14 * (geo.e + geo.l) - FX[1] * geo.a + FX[2] * geo.b + FX[3] * geo.c + FX[4] * geo.d + G[5] * (geo.l - geo.f);
  // kept as printed: F_i5X appears in both the o-sum and the (o−w) term (E39), s dropped (E40)
  const double M_Z =
      sum(FX, 1, 5) * geo.o - sum(FY, 1, 4) * (geo.e + geo.l) - FY[5] * (geo.l - geo.f) + FX[5] * (geo.o - geo.w);
  return make_wrench(F_X, F_Y, F_Z, M_X, M_Y, M_Z);
}

PaperRoller roller(const char* name, double radial, double axial) { return {std::string(name), radial, axial}; }

// Section 3.4, axis 3 (Fig. 7 left): F_X, F_Y, M_x, M_y, M_z of O1 onto T1..T4, fed with
// magnitudes (notes 4.2, magnitude reading; E49).
std::array<PaperRoller, 4> axis3_rollers(const PaperScheme& geo, const Wrench& O1) {
  const double F_X = std::abs(O1.force.x());
  const double F_Y = std::abs(O1.force.y());
  const double T2T4 = std::hypot(geo.L3, geo.B3);  // diagonal, printed with the unit [mm]: E16
  const double sin1 = geo.B3 / T2T4;               // = T1T2/T2T4 (the "=" is lost: E42)
  const double cos1 = geo.L3 / T2T4;               // = T2T3/T2T4
  const double T2T3 = geo.L3;
  const double FMx = std::abs(O1.moment.x()) / T2T4;  // couple on the diagonal pair T2, T4
  const double FMy = std::abs(O1.moment.y()) / (2 * T2T3);
  // The printed arm is T2T3 in the definition and at T2, T3; the T1 line's "T2T2" (zero) and the
  // T4 line's "T2T1²" are read as the same T2T3, since the definition gives all four rollers one
  // (F_Mz)/2. Kept although the physical arm is T1T2 = B3 (E44).
  const double FMz = std::abs(O1.moment.z()) / (2 * T2T3);
  return {
      roller("T1", F_Y / 2, F_X / 4 + FMy - FMz),
      // printed √((F_Mx cosθ1)² + (−F_Mx sinθ1)²), which the paper itself reduces to F_Mx
      roller("T2", std::hypot(FMx * cos1, -FMx * sin1), F_X / 4 + FMy + FMz),
      roller("T3", 0.0, F_X / 4 - FMy + FMz),
      // the symbolic first line; its expansion uses the signed M_X and disagrees (E46)
      roller("T4", std::hypot(-FMx * cos1 + F_Y / 2, FMx * sin1), F_X / 4 - FMy - FMz),
  };
}

// Section 3.4, axis 2 (Fig. 7 right): F_X, F_Z, M_x, M_y, M_z of O2 onto T5..T8 (the printed
// list names M_X_O1.. M_Z_O1: E28), fed with magnitudes (notes 4.2; E49).
std::array<PaperRoller, 4> axis2_rollers(const PaperScheme& geo, const Wrench& O2) {
  const double F_X = std::abs(O2.force.x());
  const double F_Z = std::abs(O2.force.z());
  const double T6T8 = std::hypot(geo.L2, geo.B2);  // "T6T48" is T6T8 (E51)
  const double T6T7 = geo.B2;
  const double T5T6 = geo.L2;
  const double cos2 = T6T7 / T6T8;
  const double sin2 = T5T6 / T6T8;                    // printed "T6T7/T6T8 = L2/…": the value L2 is kept (E50)
  const double FMx = std::abs(O2.moment.x()) / T6T8;  // couple on the diagonal pair T6, T8
  const double FMy = std::abs(O2.moment.y()) / (2 * T6T7);
  // The definition and the T7, T8 lines use T5T6; the T5 line's "T7T7" (zero) and the T6 line's
  // "T6T7" are read as T5T6 (E55). Literally, T6T7 at T6 would raise its axial load.
  const double FMz = std::abs(O2.moment.z()) / (2 * T5T6);
  return {
      roller("T5", F_Z / 2, F_X / 4 + FMy - FMz),  // printed "F_V^02/2" is F_Z^02/2 (E54)
      // the symbolic first line; the expansion's cosθ1 and "·cosθ2 + F_Z/2" are typos (E56)
      roller("T6", std::hypot(FMx * cos2, -FMx * sin2 + F_Z / 2), F_X / 4 + FMy + FMz),
      roller("T7", 0.0, F_X / 4 - FMy + FMz),
      // printed √((−F_Mx cosθ2)² + (F_Mx sinθ2)²) = F_Mx (its θ1 is harmless: E58)
      roller("T8", std::hypot(-FMx * cos2, FMx * sin2), F_X / 4 - FMy - FMz),
  };
}

}  // namespace

PaperResult paper_loads(const PaperInput& input) {
  check_input(input);
  const PaperScheme& geo = input.letters;
  const BodyLoads b = body_loads(input);
  const auto& m = input.m;

  PaperResult out;
  out.O1 = reduced_O1(geo, b);
  out.O2 = reduced_O2(geo, b);
  out.O3 = reduced_O3(geo, b);
  out.axis3 = axis3_rollers(geo, out.O1);
  out.axis2 = axis2_rollers(geo, out.O2);

  // Section 3.3 friction, literal. F_f1Z omits the orientation system m3 as extracted (E13,
  // probably an extraction loss); μ·m·g on the vertical axis is itself questionable (E14).
  const double mu_g = input.mu * input.g;
  out.friction_Z = (m[0] + m[1] + m[3]) * mu_g;
  out.friction_Y = (m[0] + m[1] + m[2] + m[3] + m[4]) * mu_g;
  out.friction_X = (m[0] + m[1] + m[2] + m[3] + m[4] + m[5]) * mu_g;

  // Section 3.4 / conclusions: F_Z_O1, F_Y_O2, F_X_O3 go to the rack and pinion drives; the paper
  // does not say where friction enters, it is added to the drive force (notes 4.7, 6).
  out.drive_Z = std::abs(out.O1.force.z()) + out.friction_Z;
  out.drive_Y = std::abs(out.O2.force.y()) + out.friction_Y;
  out.drive_X = std::abs(out.O3.force.x()) + out.friction_X;

  // Section 3.2: M_z4 = (J_z ob + J_z ef body + 2 J_z finger + J_adapt flange)·ε4, with the
  // effector's body and fingers summed by the caller; ε4 is never written in the paper (E5).
  out.Mz4 = (input.J_object + input.J_effector + input.J_flange) * input.eps4;
  return out;
}

}  // namespace gantry
