// The exact envelope's search, private to the library (compute_envelope in envelope.cpp): its
// coordinates (plan.cpp), the loads' trigonometric series over the angles at every vertex
// (series.cpp), the branch and bound of the multi-affine loads over the angles (affine_search.cpp)
// and of the rollers' piecewise-linear reactions over the box and the angles (roller_search.cpp),
// and the brute-force sweep it is tested against (sweep.cpp). docs/theory.md 3.5 gives the
// argument.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include "gantry/loads/envelope.hpp"
#include "gantry/model/roller_system.hpp"

namespace gantry::envelope_detail {

using Complex = std::complex<double>;
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A continuous dimension searched as a box: a linear position or an acceleration.
struct BoxDim {
  int axis;
  bool accel;
  double lo, hi;
};

// A rotary angle, searched through its trigonometric polynomial of degree K.
struct AngleDim {
  int axis;
  double lo, hi;  // the search interval, at most one turn
  int K;
};

// The discrete part of a configuration: payload and the rotary axes' speeds.
struct Case {
  bool payload = true;
  std::vector<double> v;  // per axis
};

// The search's coordinates, and the records every algorithm below works on: for every case, vertex
// of the box and angle sample, the loads that are multi-affine in the box coordinates (centre
// wrenches, drives, and the right-hand sides of the roller equations).
struct Plan {
  std::vector<BoxDim> box;
  std::vector<AngleDim> angles;
  std::vector<Case> cases;
  std::vector<int> roller_axes;
  int n_rec = 0;                           // record length: 6 per axis, 1 per axis, 6 per roller axis,
                                           // then one per parallel drive (share_first)
  std::vector<int> share_first;            // per axis: the record of its first parallel drive, -1
  int nv = 1;                              // 2^box.size()
  int S = 1;                               // angle samples = harmonics, the product of (2K+1)
  std::vector<std::vector<int>> harmonic;  // S x angles: h_r in [-K_r, K_r]
  std::vector<std::vector<int>> sample;    // S x angles: sample index s_r in [0, 2K_r+1)
  std::vector<double> ref_q;               // positions of the axes not searched
};

inline int centre_rec(int k, int c) { return 6 * k + c; }
inline int drive_rec(int n_axes, int k) { return 6 * n_axes + k; }
inline int guide_rec(int n_axes, int ri, int c) { return 7 * n_axes + 6 * ri + c; }

inline double clamp_ref(double lo, double hi) { return std::clamp(0.0, lo, hi); }

// plan.cpp
void check_structure(const Model& model);
Plan make_plan(const Model& model);
// A point of the search: a case, box coordinates and angles.
State state_at(const Model& model, const Plan& p, int c, const std::vector<double>& x,
               const std::vector<double>& theta);
std::vector<double> vertex_x(const Plan& p, int v);
std::vector<double> reference_angles(const Plan& p);

// series.cpp
// Trigonometric-polynomial coefficients of every record in the angles, per case and vertex. A
// record whose 2K+1 samples agree is constant (a nonzero polynomial of degree K has at most 2K
// roots a turn), and keeps only its mean.
struct Series {
  int S = 1, n_rec = 0, nv = 1;
  std::vector<double> mean;      // [(case * nv + v) * n_rec + j]
  std::vector<int> first;        // index into pool of a varying record's S coefficients, or -1
  std::vector<Complex> pool;     // the coefficients of the varying records only
  std::vector<char> varies;      // [(case * nv + v) * n_rec + j]
  std::vector<double> scale;     // per record: largest |value| seen
  std::vector<char> any_varies;  // [case * n_rec + j]

  size_t flag(int cs, int v, int j) const { return (static_cast<size_t>(cs) * nv + v) * n_rec + j; }
  // harmonic h of the record; slot 0 of a constant record holds its value
  Complex coef(int cs, int v, int h, int j) const {
    const int f = first[flag(cs, v, j)];
    if (f < 0) return h == 0 ? Complex(mean[flag(cs, v, j)], 0) : Complex(0, 0);
    return pool[static_cast<size_t>(f) + h];
  }
};
void sample_series(const Model& model, const Plan& p, Envelope& env, Series& ser, std::vector<double>& all);
// e^{i h.theta} for every harmonic
inline void phases(const Plan& p, const std::vector<double>& theta, std::vector<Complex>& out) {
  out.resize(p.S);
  for (int h = 0; h < p.S; ++h) {
    double ph = 0;
    for (size_t r = 0; r < p.angles.size(); ++r) ph += p.harmonic[h][r] * theta[r];
    out[h] = Complex(std::cos(ph), std::sin(ph));
  }
}

// (inline: the searches in the other files call them in their innermost loops)
// value of record j at (case, vertex) for the given phases
inline double series_value(const Series& ser, int cs, int v, int j, const std::vector<Complex>& ph) {
  if (!ser.varies[ser.flag(cs, v, j)]) return ser.coef(cs, v, 0, j).real();
  double f = 0;
  for (int h = 0; h < ser.S; ++h) f += (ser.coef(cs, v, h, j) * ph[h]).real();
  return f;
}

// affine_search.cpp
struct Best {
  double value;
  double bound;
  int cs = 0, v = 0;
  std::vector<double> theta;
};
// Extreme (sign = +1 max, -1 min) of record j over the box and the angles, for one case.
// f(theta) at each vertex is a trigonometric polynomial; on an angle box of half-widths w around
// theta_c, f <= f(theta_c) + sum_r |df/dtheta_r| w_r + 1/2 sum_rr' B_rr' w_r w_r', with
// |d2f/dtheta_r dtheta_r'| <= B_rr' = sum_h |c_h| |h_r h_r'| (Taylor with the remainder bounded).
void search_affine(const Plan& p, const Series& ser, int cs, int j, double sign, double tol, long max_boxes,
                   long& total_boxes, Best& best);

// roller_search.cpp
struct RollerObjective {
  double best_max = -kInf, best_min = kInf, bound_max = -kInf, bound_min = kInf;
  State at_max, at_min;
};

// Branch and bound over (box x angles) for every unknown of axis k's rollers, in one case. On a
// box, the right-hand sides fill the convex hull of the corners' (multilinear in the box) moved
// by at most dtheta over the angles; a piece whose inequality fails at every corner by more than
// that holds nowhere in it, and every reaction is bounded by the extremes of the remaining pieces'
// linear maps at the corners.
void search_rollers(const Model& model, const Plan& p, const Series& ser, int cs, int ri, double rel_tol,
                    long max_boxes, const std::vector<RollerPiece>& pieces, std::vector<RollerObjective>& obj,
                    Envelope& env);

}  // namespace gantry::envelope_detail
