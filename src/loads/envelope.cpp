#include "gantry/loads/envelope.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <queue>

#include "gantry/loads/body_loads.hpp"
#include "gantry/loads/centre_loads.hpp"
#include "gantry/loads/distribution.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/loads/kinematics.hpp"
#include "gantry/loads/roller_solver.hpp"

namespace gantry {
namespace {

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
  int n_rec = 0;                           // record length: 6 per axis, 1 per axis, 6 per roller axis
  int nv = 1;                              // 2^box.size()
  int S = 1;                               // angle samples = harmonics, the product of (2K+1)
  std::vector<std::vector<int>> harmonic;  // S x angles: h_r in [-K_r, K_r]
  std::vector<std::vector<int>> sample;    // S x angles: sample index s_r in [0, 2K_r+1)
  std::vector<double> ref_q;               // positions of the axes not searched
};

int centre_rec(int k, int c) { return 6 * k + c; }
int drive_rec(int n_axes, int k) { return 6 * n_axes + k; }
int guide_rec(int n_axes, int ri, int c) { return 7 * n_axes + 6 * ri + c; }

double clamp_ref(double lo, double hi) { return std::clamp(0.0, lo, hi); }

// Linear positions enter the loads of the centres inboard of them only (the centre moves with
// the rest); a linear axis outboard of a rotary one would make them quadratic (centrifugal force
// times lever), which the vertex argument does not cover.
void check_structure(const Model& model) {
  for (int k = 0; k < model.n_axes(); ++k)
    for (int r = 0; r < k; ++r)
      if (model.axes[k].kind == AxisKind::linear && model.axes[r].kind == AxisKind::rotary)
        throw InputError(model.axes[k].source,
                         fmt::format("axis '{}' is linear and outboard of the rotary axis '{}': the exact envelope "
                                     "searches chains whose rotary axes are outboard of every linear axis, expected "
                                     "the linear axes first",
                                     model.axes[k].name, model.axes[r].name));
}

Plan make_plan(const Model& model) {
  Plan p;
  const int n = model.n_axes();
  p.ref_q.resize(n);
  int first_rotary = -1;
  for (int k = 0; k < n; ++k) {
    const Axis& a = model.axes[k];
    p.ref_q[k] = clamp_ref(a.range_min, a.range_max);
    bool loads_a_centre = false;  // some centre is fixed inboard of this axis
    for (int j = 0; j < n; ++j) loads_a_centre |= model.axes[j].carrier_link(j) < k;
    if (a.kind == AxisKind::linear && loads_a_centre && a.range_max > a.range_min)
      p.box.push_back({k, false, a.range_min, a.range_max});
    if (a.kind == AxisKind::rotary && a.range_max > a.range_min) {
      if (first_rotary < 0) first_rotary = k;
      // degree of the loads in this angle: 2 for the innermost rotary axis (a rotation of the
      // outboard bodies, times the rotation in r x F or R I R^T), one more when an inboard
      // rotary axis spins (its rate seen from the rotating frame); docs/theory.md
      const int K = first_rotary == k ? 2 : 3;
      p.angles.push_back({k, a.range_min, std::min(a.range_max, a.range_min + kTwoPi), K});
    }
  }
  for (int k = 0; k < n; ++k) {
    const double A = std::max(model.axes[k].a_max, model.axes[k].d_max);
    if (A > 0) p.box.push_back({k, true, -A, A});
  }
  GANTRY_THROW_UNLESS(p.box.size() <= 20, "too many search dimensions for the envelope");
  p.nv = 1 << p.box.size();

  bool any_payload = false;
  for (const Body& b : model.bodies) any_payload |= b.payload;
  std::vector<Case> cases{{true, std::vector<double>(n, 0.0)}};
  for (int k = 0; k < n; ++k) {
    const Axis& a = model.axes[k];
    if (a.kind != AxisKind::rotary || a.v_max <= 0) continue;
    std::vector<Case> more;
    for (const Case& c : cases)
      for (const double s : {0.0, 1.0, -1.0}) {
        Case d = c;
        d.v[k] = s * a.v_max;
        more.push_back(d);
      }
    cases = more;
  }
  for (const Case& c : cases) {
    p.cases.push_back(c);
    if (any_payload) p.cases.push_back({false, c.v});
  }

  for (int k = 0; k < n; ++k)
    if (!model.axes[k].rollers.empty()) p.roller_axes.push_back(k);
  p.n_rec = 7 * n + 6 * static_cast<int>(p.roller_axes.size());

  // tensor grid of harmonics h and samples s, in the same order (S of each)
  p.harmonic.assign(1, {});
  p.sample.assign(1, {});
  for (const AngleDim& ad : p.angles) {
    std::vector<std::vector<int>> h2, s2;
    for (size_t i = 0; i < p.harmonic.size(); ++i)
      for (int t = 0; t < 2 * ad.K + 1; ++t) {
        h2.push_back(p.harmonic[i]);
        h2.back().push_back(t - ad.K);
        s2.push_back(p.sample[i]);
        s2.back().push_back(t);
      }
    p.harmonic = h2;
    p.sample = s2;
  }
  p.S = static_cast<int>(p.harmonic.size());
  return p;
}

// A point of the search: a case, box coordinates and angles.
State state_at(const Model& model, const Plan& p, int c, const std::vector<double>& x,
               const std::vector<double>& theta) {
  State s = State::rest(model);
  s.q = p.ref_q;
  s.payload = p.cases[c].payload;
  s.v = p.cases[c].v;
  for (size_t i = 0; i < p.box.size(); ++i) (p.box[i].accel ? s.a : s.q)[p.box[i].axis] = x[i];
  for (size_t r = 0; r < p.angles.size(); ++r) s.q[p.angles[r].axis] = theta[r];
  return s;
}

std::vector<double> vertex_x(const Plan& p, int v) {
  std::vector<double> x(p.box.size());
  for (size_t i = 0; i < p.box.size(); ++i) x[i] = (v >> i) & 1 ? p.box[i].hi : p.box[i].lo;
  return x;
}

std::vector<double> reference_angles(const Plan& p) {
  std::vector<double> t;
  for (const AngleDim& a : p.angles) t.push_back(clamp_ref(a.lo, a.hi));
  return t;
}

// The multi-affine loads at one state, without the rollers.
void record(const Model& model, const Plan& p, const State& s, Data& data, double* out) {
  compute_kinematics(model, s, data);
  compute_link_loads(model, s, data);
  reduce_loads_to_centres(model, data);
  const int n = model.n_axes();
  int ri = 0;
  for (int k = 0; k < n; ++k) {
    const Wrench& w = data.axis[k].centre_load_W;
    for (int c = 0; c < 3; ++c) out[centre_rec(k, c)] = w.force[c], out[centre_rec(k, 3 + c)] = w.moment[c];
    const Vector6 b = split_drive_load(model, data, k);
    out[drive_rec(n, k)] = data.axis[k].drive;
    if (ri < static_cast<int>(p.roller_axes.size()) && p.roller_axes[ri] == k) {
      for (int c = 0; c < 6; ++c) out[guide_rec(n, ri, c)] = b[c];
      ++ri;
    }
  }
}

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

void sample_series(const Model& model, const Plan& p, Envelope& env, Series& ser, std::vector<double>& all) {
  ser.pool.clear();
  ser.S = p.S;
  ser.n_rec = p.n_rec;
  ser.nv = p.nv;
  const size_t n_cases = p.cases.size();
  ser.mean.assign(n_cases * p.nv * p.n_rec, 0.0);
  ser.first.assign(n_cases * p.nv * p.n_rec, -1);
  ser.varies.assign(n_cases * p.nv * p.n_rec, 0);
  ser.any_varies.assign(n_cases * p.n_rec, 0);
  ser.scale.assign(p.n_rec, 0.0);
  std::vector<double> theta(p.angles.size());
  Data data(model);
  // The loads are affine in the accelerations at fixed positions, angles and speeds, so a vertex
  // is the load at zero acceleration plus +-(its change for each acceleration at +A): 1 + n_a
  // evaluations per corner of the positions instead of 2^n_a.
  std::vector<int> accel_dims, pos_dims;
  for (size_t i = 0; i < p.box.size(); ++i) (p.box[i].accel ? accel_dims : pos_dims).push_back(static_cast<int>(i));
  all.assign(static_cast<size_t>(p.nv) * p.S * p.n_rec, 0.0);  // [(v * S + s) * n_rec + j]
  std::vector<double> base(p.n_rec), step(accel_dims.size() * p.n_rec), corners;
  for (size_t cs = 0; cs < n_cases; ++cs) {
    for (int s = 0; s < p.S; ++s) {
      for (size_t r = 0; r < p.angles.size(); ++r) theta[r] = kTwoPi * p.sample[s][r] / (2 * p.angles[r].K + 1);
      for (int pv = 0; pv < (1 << pos_dims.size()); ++pv) {
        std::vector<double> x(p.box.size(), 0.0);
        int v0 = 0;
        for (size_t i = 0; i < pos_dims.size(); ++i) {
          const bool high = (pv >> i) & 1;
          x[pos_dims[i]] = high ? p.box[pos_dims[i]].hi : p.box[pos_dims[i]].lo;
          if (high) v0 |= 1 << pos_dims[i];
        }
        record(model, p, state_at(model, p, static_cast<int>(cs), x, theta), data, base.data());
        ++env.evaluations;
        for (size_t i = 0; i < accel_dims.size(); ++i) {
          std::vector<double> xa = x;
          xa[accel_dims[i]] = p.box[accel_dims[i]].hi;
          record(model, p, state_at(model, p, static_cast<int>(cs), xa, theta), data, &step[i * p.n_rec]);
          ++env.evaluations;
          for (int j = 0; j < p.n_rec; ++j) step[i * p.n_rec + j] -= base[j];
        }
        // every sign pattern of the accelerations, by doubling: start from all at -A and add
        // 2 x (change at +A) for each acceleration in turn (vectorisable, no branches)
        const int na = static_cast<int>(accel_dims.size());
        corners.resize((size_t{1} << na) * p.n_rec);
        for (int j = 0; j < p.n_rec; ++j) {
          double f = base[j];
          for (int i = 0; i < na; ++i) f -= step[i * p.n_rec + j];
          corners[j] = f;
        }
        for (int i = 0; i < na; ++i) {
          const double* st = &step[i * p.n_rec];
          for (int k = 0; k < (1 << i); ++k) {
            const double* from = &corners[static_cast<size_t>(k) * p.n_rec];
            double* to = &corners[static_cast<size_t>(k | (1 << i)) * p.n_rec];
            for (int j = 0; j < p.n_rec; ++j) to[j] = from[j] + 2 * st[j];
          }
        }
        for (int av = 0; av < (1 << na); ++av) {
          int v = v0;
          for (int i = 0; i < na; ++i)
            if ((av >> i) & 1) v |= 1 << accel_dims[i];
          std::copy_n(&corners[static_cast<size_t>(av) * p.n_rec], p.n_rec,
                      &all[(static_cast<size_t>(v) * p.S + s) * p.n_rec]);
        }
      }
    }
    for (int v = 0; v < p.nv; ++v) {
      const double* rawv = &all[static_cast<size_t>(v) * p.S * p.n_rec];
      const auto raw_at = [&](size_t idx) { return rawv[idx]; };
      for (int j = 0; j < p.n_rec; ++j) {
        double lo = kInf, hi = -kInf, mean = 0;
        for (int s = 0; s < p.S; ++s) {
          const double f = raw_at(s * p.n_rec + j);
          lo = std::min(lo, f), hi = std::max(hi, f), mean += f;
          ser.scale[j] = std::max(ser.scale[j], std::abs(f));
        }
        mean /= p.S;
        const int csi = static_cast<int>(cs);
        ser.mean[ser.flag(csi, v, j)] = mean;
        if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) continue;
        ser.varies[ser.flag(csi, v, j)] = 1;
        ser.any_varies[cs * p.n_rec + j] = 1;
        ser.first[ser.flag(csi, v, j)] = static_cast<int>(ser.pool.size());
        ser.pool.resize(ser.pool.size() + p.S);
        // discrete Fourier transform on the tensor grid: exact for degree <= K (no aliasing)
        for (int h = 0; h < p.S; ++h) {
          Complex sum = 0;
          for (int s = 0; s < p.S; ++s) {
            double phase = 0;
            for (size_t r = 0; r < p.angles.size(); ++r)
              phase -= kTwoPi * p.harmonic[h][r] * p.sample[s][r] / (2 * p.angles[r].K + 1);
            sum += raw_at(s * p.n_rec + j) * Complex(std::cos(phase), std::sin(phase));
          }
          ser.pool[static_cast<size_t>(ser.first[ser.flag(csi, v, j)]) + h] = sum / static_cast<double>(p.S);
        }
      }
    }
  }
}

// e^{i h.theta} for every harmonic
void phases(const Plan& p, const std::vector<double>& theta, std::vector<Complex>& out) {
  out.resize(p.S);
  for (int h = 0; h < p.S; ++h) {
    double ph = 0;
    for (size_t r = 0; r < p.angles.size(); ++r) ph += p.harmonic[h][r] * theta[r];
    out[h] = Complex(std::cos(ph), std::sin(ph));
  }
}

// value of record j at (case, vertex) for the given phases
double series_value(const Series& ser, int cs, int v, int j, const std::vector<Complex>& ph) {
  if (!ser.varies[ser.flag(cs, v, j)]) return ser.coef(cs, v, 0, j).real();
  double f = 0;
  for (int h = 0; h < ser.S; ++h) f += (ser.coef(cs, v, h, j) * ph[h]).real();
  return f;
}

// ---- multi-affine loads: vertices, then branch and bound over the angles --------------------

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
                   long& total_boxes, Best& best) {
  long boxes = 0;
  const size_t m = p.angles.size();
  std::vector<Complex> ph;
  if (m == 0 || !ser.any_varies[cs * p.n_rec + j]) {
    const std::vector<double> t = reference_angles(p);
    phases(p, t, ph);
    for (int v = 0; v < p.nv; ++v) {
      const double f = sign * series_value(ser, cs, v, j, ph);
      if (f > best.value) best = {f, std::max(best.bound, f), cs, v, t};
      best.bound = std::max(best.bound, f);
    }
    return;
  }
  // curvature bounds per vertex
  std::vector<double> B(static_cast<size_t>(p.nv) * m * m, 0.0);
  for (int v = 0; v < p.nv; ++v)
    if (ser.varies[ser.flag(cs, v, j)])
      for (int h = 0; h < p.S; ++h) {
        const double a = std::abs(ser.coef(cs, v, h, j));
        for (size_t r = 0; r < m; ++r)
          for (size_t q = 0; q < m; ++q) B[(v * m + r) * m + q] += a * std::abs(p.harmonic[h][r] * p.harmonic[h][q]);
      }
  struct ABox {
    std::vector<double> lo, hi;
    double ub = 0;
    int split = 0;  // the angle the bound is most sensitive to
    bool operator<(const ABox& o) const { return ub < o.ub; }
  };
  std::vector<double> tc(m), w(m), grad(m), spread(m);
  // evaluates a box: attained values at its centre (they update best) and its upper bound
  const auto evaluate = [&](ABox& b) {
    ++boxes;
    for (size_t r = 0; r < m; ++r) tc[r] = 0.5 * (b.lo[r] + b.hi[r]), w[r] = 0.5 * (b.hi[r] - b.lo[r]);
    phases(p, tc, ph);
    double ub = -kInf;
    std::fill(spread.begin(), spread.end(), 0.0);
    for (int v = 0; v < p.nv; ++v) {
      double f = 0, u = 0;
      if (!ser.varies[ser.flag(cs, v, j)]) {
        f = u = sign * ser.coef(cs, v, 0, j).real();
      } else {
        std::fill(grad.begin(), grad.end(), 0.0);
        for (int h = 0; h < p.S; ++h) {
          const Complex t = ser.coef(cs, v, h, j) * ph[h];
          f += t.real();
          for (size_t r = 0; r < m; ++r) grad[r] -= p.harmonic[h][r] * t.imag();  // d/dtheta of Re(c e^{i h theta})
        }
        f *= sign;
        u = f;
        for (size_t r = 0; r < m; ++r) {
          double second = 0;
          for (size_t q = 0; q < m; ++q) second += B[(v * m + r) * m + q] * w[q];
          u += std::abs(grad[r]) * w[r] + 0.5 * second * w[r];
          spread[r] = std::max(spread[r], (std::abs(grad[r]) + second) * w[r]);
        }
      }
      if (f > best.value) best = {f, best.bound, cs, v, tc};
      ub = std::max(ub, u);
    }
    b.ub = ub;
    b.split = static_cast<int>(std::max_element(spread.begin(), spread.end()) - spread.begin());
  };
  // best first: the box with the highest bound is split until no box can beat the best by tol
  std::priority_queue<ABox> queue;
  ABox root;
  for (const AngleDim& a : p.angles) root.lo.push_back(a.lo), root.hi.push_back(a.hi);
  // the ends of a partial range are where a load often peaks, and no box centre reaches them
  for (int corner = 0; corner < (1 << m); ++corner) {
    std::vector<double> t(m);
    for (size_t r = 0; r < m; ++r) t[r] = (corner >> r) & 1 ? root.hi[r] : root.lo[r];
    phases(p, t, ph);
    for (int v = 0; v < p.nv; ++v) {
      const double f = sign * series_value(ser, cs, v, j, ph);
      if (f > best.value) best = {f, best.bound, cs, v, t};
    }
  }
  evaluate(root);
  queue.push(root);
  double leaf_bound = -kInf;
  while (!queue.empty()) {
    ABox b = queue.top();
    if (b.ub <= best.value + tol || boxes >= max_boxes) {
      leaf_bound = b.ub;  // the highest bound left: no point of any box exceeds it
      break;
    }
    queue.pop();
    const int r = b.split;
    ABox left = b, right = b;
    left.hi[r] = right.lo[r] = 0.5 * (b.lo[r] + b.hi[r]);
    evaluate(left);
    evaluate(right);
    queue.push(left);
    queue.push(right);
  }
  best.bound = std::max({best.bound, leaf_bound, best.value});
  total_boxes += boxes;
}

// ---- rollers: piecewise linear in the guide load -------------------------------------------

Vector6 unscaled(Vector6 b, double length) {
  b.tail<3>() *= length;
  return b;
}

struct RollerObjective {
  double best_max = -kInf, best_min = kInf, bound_max = -kInf, bound_min = kInf;
  State at_max, at_min;
};

// The reactions at one scaled right-hand side: the piece whose inequalities hold, or the solver
// where rounding leaves none (or the load cannot be balanced). This scans the pieces itself
// rather than calling solve_roller_reactions with a hint: on the FP 4 that made the whole
// envelope 30 % slower (0.69 -> 1.0 ms), the corners of a box being spread over few pieces.
RollerVector reactions_at(const RollerSystem& sys, const std::vector<RollerPiece>& pieces, const Vector6& bs,
                          bool& balanced, int& piece) {
  const double tol = 1e-12 * bs.norm();
  for (size_t pi = 0; pi < pieces.size(); ++pi) {
    const RollerPiece& pc = pieces[pi];
    if (!pc.spans) continue;
    bool holds = true;
    for (size_t g = 0; g < pc.ineq.size() && holds; ++g) holds = pc.ineq[g].dot(bs) >= -tol * pc.ineq_norm[g];
    if (!holds) continue;
    RollerVector x = RollerVector::Zero(sys.A.cols());
    const Eigen::VectorXd xf = pc.P * bs;
    for (size_t c = 0; c < pc.cols.size(); ++c)
      x[pc.cols[c]] = std::max(xf[static_cast<Eigen::Index>(c)], sys.unilateral[pc.cols[c]] ? 0.0 : -kInf);
    // a piece holds only for a load the rollers balance
    if ((sys.A * x - bs).norm() <= 1e-9 * bs.norm() + 1e-12) {
      balanced = true;
      piece = static_cast<int>(pi);
      return x;
    }
  }
  const RollerSolution sol = solve_roller_reactions(sys, unscaled(bs, sys.length_scale));
  balanced = sol.balanced;
  piece = -1;
  return sol.x;
}

// Branch and bound over (box x angles) for every unknown of axis k's rollers, in one case. On a
// box, the right-hand sides fill the convex hull of the corners' (multilinear in the box) moved
// by at most dtheta over the angles; a piece whose inequality fails at every corner by more than
// that holds nowhere in it, and every reaction is bounded by the extremes of the remaining pieces'
// linear maps at the corners.
void search_rollers(const Model& model, const Plan& p, const Series& ser, int cs, int ri, double rel_tol,
                    long max_boxes, const std::vector<RollerPiece>& pieces, std::vector<RollerObjective>& obj,
                    Envelope& env) {
  const int n = model.n_axes();
  const int k = p.roller_axes[ri];
  const RollerSystem& sys = model.axes[k].guide;
  const double len = sys.length_scale;
  const int nu = static_cast<int>(sys.A.cols());
  const size_t m = p.angles.size();

  // the box dimensions this axis' guide load depends on (multi-affine: a dimension it does not
  // vary along at any vertex pair is one it does not depend on anywhere)
  double bscale = 0;
  for (int c = 0; c < 6; ++c) bscale = std::max(bscale, ser.scale[guide_rec(n, ri, c)] / (c < 3 ? 1.0 : len));
  std::vector<int> rel;
  for (size_t i = 0; i < p.box.size(); ++i) {
    bool depends = false;
    for (int v = 0; v < p.nv && !depends; ++v) {
      if ((v >> i) & 1) continue;
      for (int c = 0; c < 6; ++c) {
        const int j = guide_rec(n, ri, c);
        const int w = v | (1 << i);
        depends |= ser.varies[ser.flag(cs, v, j)] || ser.varies[ser.flag(cs, w, j)] ||
                   std::abs(ser.coef(cs, v, 0, j) - ser.coef(cs, w, 0, j)) > 1e-13 * bscale * (c < 3 ? 1.0 : len);
      }
    }
    if (depends) rel.push_back(static_cast<int>(i));
  }
  const int nr = static_cast<int>(rel.size());
  const int nc = 1 << nr;
  std::vector<int> root_v(nc);  // root vertices over the relevant dimensions, the others low
  for (int c = 0; c < nc; ++c) {
    int v = 0;
    for (int i = 0; i < nr; ++i)
      if ((c >> i) & 1) v |= 1 << rel[i];
    root_v[c] = v;
  }
  bool angle_dep = false;
  std::vector<double> amp(m, 0.0);  // bound on |d b / d theta_r| (scaled norm)
  for (int c = 0; c < nc; ++c) {
    std::vector<Vector6> per_r(m, Vector6::Zero());
    for (int comp = 0; comp < 6; ++comp) {
      const int j = guide_rec(n, ri, comp);
      if (!ser.varies[ser.flag(cs, root_v[c], j)]) continue;
      angle_dep = true;
      for (int h = 0; h < p.S; ++h)
        for (size_t r = 0; r < m; ++r)
          per_r[r][comp] +=
              std::abs(ser.coef(cs, root_v[c], h, j)) * std::abs(p.harmonic[h][r]) / (comp < 3 ? 1.0 : len);
    }
    for (size_t r = 0; r < m; ++r) amp[r] = std::max(amp[r], per_r[r].norm());
  }

  struct RBox {
    std::vector<double> t0, t1;  // normalised coordinates [0, 1] of the relevant dimensions
    std::vector<double> lo, hi;  // angles
  };
  RBox root;
  root.t0.assign(nr, 0.0);
  root.t1.assign(nr, 1.0);
  for (const AngleDim& a : p.angles) {
    const double ref = clamp_ref(a.lo, a.hi);  // without angle dependence, any angle will do
    root.lo.push_back(angle_dep ? a.lo : ref);
    root.hi.push_back(angle_dep ? a.hi : ref);
  }
  std::vector<RBox> stack{root};

  std::vector<double> tol(nu);
  for (int u = 0; u < nu; ++u) tol[u] = rel_tol * bscale * 10 + 1e-12;
  const double round = 1e-12 * bscale;
  std::vector<Vector6> corner(nc);
  std::vector<double> tc(m), t(nr);
  std::vector<Complex> ph;
  std::vector<char> possible(pieces.size());
  std::vector<double> ub(nu), lb(nu);
  long boxes = 0;
  bool tipped = false;
  State tip_state;
  const auto point_state = [&](const std::vector<double>& tt, const std::vector<double>& theta) {
    std::vector<double> x = vertex_x(p, 0);
    for (int i = 0; i < nr; ++i) {
      const BoxDim& d = p.box[rel[i]];
      x[rel[i]] = tt[i] >= 1 ? d.hi : tt[i] <= 0 ? d.lo : d.lo + tt[i] * (d.hi - d.lo);
    }
    return state_at(model, p, cs, x, theta);
  };
  while (!stack.empty()) {
    const RBox b = stack.back();
    stack.pop_back();
    ++boxes;
    for (size_t r = 0; r < m; ++r) tc[r] = 0.5 * (b.lo[r] + b.hi[r]);
    phases(p, tc, ph);
    for (int c = 0; c < nc; ++c)
      for (int comp = 0; comp < 6; ++comp)
        corner[c][comp] = series_value(ser, cs, root_v[c], guide_rec(n, ri, comp), ph) / (comp < 3 ? 1.0 : len);
    // corners of the sub-box: the multilinear function restricted one dimension at a time
    for (int i = 0; i < nr; ++i)
      for (int c = 0; c < nc; ++c) {
        if ((c >> i) & 1) continue;
        const Vector6 f0 = corner[c], f1 = corner[c | (1 << i)];
        corner[c] = f0 + b.t0[i] * (f1 - f0);
        corner[c | (1 << i)] = f0 + b.t1[i] * (f1 - f0);
      }
    double dtheta = 0;
    for (size_t r = 0; r < m; ++r) dtheta += amp[r] * 0.5 * (b.hi[r] - b.lo[r]);

    // attained values at the corners
    int piece0 = -2;
    bool one_piece = dtheta == 0;
    for (int c = 0; c < nc; ++c) {
      bool balanced = true;
      int piece = -1;
      const RollerVector x = reactions_at(sys, pieces, corner[c], balanced, piece);
      if (!balanced && !tipped) {
        for (int i = 0; i < nr; ++i) t[i] = (c >> i) & 1 ? b.t1[i] : b.t0[i];
        tip_state = point_state(t, tc);
        tipped = true;
      }
      if (piece0 == -2) piece0 = piece;
      one_piece &= piece >= 0 && piece == piece0;
      for (int u = 0; u < nu; ++u) {
        obj[u].bound_max = std::max(obj[u].bound_max, x[u]);
        obj[u].bound_min = std::min(obj[u].bound_min, x[u]);
      }
      for (int u = 0; u < nu; ++u) {
        if (x[u] > obj[u].best_max || x[u] < obj[u].best_min) {
          for (int i = 0; i < nr; ++i) t[i] = (c >> i) & 1 ? b.t1[i] : b.t0[i];
          if (x[u] > obj[u].best_max) obj[u].best_max = x[u], obj[u].at_max = point_state(t, tc);
          if (x[u] < obj[u].best_min) obj[u].best_min = x[u], obj[u].at_min = point_state(t, tc);
        }
      }
    }
    // all corners in one piece: so is their convex hull (a piece's region is convex), where the
    // reactions are linear and their extremes are at the corners, just counted
    if (one_piece) continue;
    // bounds from the pieces that can hold somewhere in the box
    std::fill(ub.begin(), ub.end(), -kInf);
    std::fill(lb.begin(), lb.end(), kInf);
    for (size_t pi = 0; pi < pieces.size(); ++pi) {
      const RollerPiece& pc = pieces[pi];
      bool can = true;
      for (size_t g = 0; g < pc.ineq.size() && can; ++g) {
        const double margin = pc.ineq_norm[g] * (dtheta + round);
        double best = -kInf;
        for (int c = 0; c < nc && best < -margin; ++c) best = std::max(best, pc.ineq[g].dot(corner[c]));
        can = best >= -margin;
      }
      if (!can) continue;
      std::vector<char> in(nu, 0);
      for (size_t r = 0; r < pc.cols.size(); ++r) {
        const int u = pc.cols[r];
        in[u] = 1;
        double hi = -kInf, lo = kInf;
        for (int c = 0; c < nc; ++c) {
          const double v = pc.P.row(static_cast<Eigen::Index>(r)).dot(corner[c]);
          hi = std::max(hi, v), lo = std::min(lo, v);
        }
        ub[u] = std::max(ub[u], hi + pc.row_norm[r] * dtheta);
        lb[u] = std::min(lb[u], lo - pc.row_norm[r] * dtheta);
      }
      for (int u = 0; u < nu; ++u)
        if (!in[u]) ub[u] = std::max(ub[u], 0.0), lb[u] = std::min(lb[u], 0.0);
    }
    bool split = false;
    for (int u = 0; u < nu; ++u) {
      if (sys.unilateral[u]) lb[u] = std::max(lb[u], 0.0);
      split |= ub[u] > obj[u].best_max + tol[u] || lb[u] < obj[u].best_min - tol[u];
    }
    if (!split || boxes >= max_boxes) {
      for (int u = 0; u < nu; ++u) {
        obj[u].bound_max = std::max(obj[u].bound_max, ub[u]);
        obj[u].bound_min = std::min(obj[u].bound_min, lb[u]);
      }
      continue;
    }
    // split the dimension along which the right-hand side moves most
    double widest = -1;
    int dim = -1;
    bool is_angle = false;
    for (int i = 0; i < nr; ++i) {
      double spread = 0;
      for (int c = 0; c < nc; ++c)
        if (!((c >> i) & 1)) spread = std::max(spread, (corner[c | (1 << i)] - corner[c]).norm());
      if (spread > widest) widest = spread, dim = i, is_angle = false;
    }
    for (size_t r = 0; r < m; ++r)
      if (amp[r] * (b.hi[r] - b.lo[r]) > widest)
        widest = amp[r] * (b.hi[r] - b.lo[r]), dim = static_cast<int>(r), is_angle = true;
    RBox left = b, right = b;
    if (is_angle)
      left.hi[dim] = right.lo[dim] = 0.5 * (b.lo[dim] + b.hi[dim]);
    else
      left.t1[dim] = right.t0[dim] = 0.5 * (b.t0[dim] + b.t1[dim]);
    stack.push_back(left);
    stack.push_back(right);
  }
  env.boxes += boxes;
  if (tipped && std::none_of(env.tips.begin(), env.tips.end(), [&](const TipCase& c) { return c.axis == k; }))
    env.tips.push_back({k, tip_state});
  if (tipped)
    env.warnings.push_back(
        fmt::format("the rollers of axis '{}' cannot balance the load in some configurations (the "
                    "member tips): check the layout with gantry loads",
                    model.axes[k].name));
  if (boxes >= max_boxes)
    env.warnings.push_back(
        fmt::format("the roller search of axis '{}' stopped at {} boxes: its bounds are wider than "
                    "the tolerance",
                    model.axes[k].name, max_boxes));
}

// Results that are right but physically questionable are said, not left in the numbers: a
// drive whose load changes sign within the range crosses its backlash (the pinion changes tooth
// flank, the gearbox its lost motion), and a cam follower that lifts off leaves its rail and lands
// again with an impact unless the guide is preloaded.
void warn_questionable(const Model& model, Envelope& env) {
  std::vector<std::string> lifting(model.axes.size());
  for (QuantityEnvelope& q : env.quantities) {
    if (q.kind == QuantityKind::drive) {
      const double scale = std::max(std::abs(q.max.value), std::abs(q.min.value));
      q.reverses = q.max.value > 1e-9 * scale && q.min.value < -1e-9 * scale;
      if (q.reverses)
        env.warnings.push_back(fmt::format("{}: the drive reverses within the range ({:.1f} to {:.1f} {}): its "
                                           "backlash is crossed, expected a preloaded drive or a one-sided load",
                                           q.name, q.min.value, q.max.value, q.unit));
    }
    if (q.lift_off) lifting[q.axis] += (lifting[q.axis].empty() ? "" : ", ") + model.axes[q.axis].rollers[q.index].name;
  }
  for (size_t k = 0; k < lifting.size(); ++k)
    if (!lifting[k].empty())
      env.warnings.push_back(fmt::format("axis '{}': roller(s) {} lift off in some configurations (minimum load 0), "
                                         "expected a preloaded guide there",
                                         model.axes[k].name, lifting[k]));
}

}  // namespace

std::vector<QuantityEnvelope> envelope_quantities(const Model& model) {
  std::vector<QuantityEnvelope> out;
  for (LoadQuantity& q : load_quantities(model)) out.emplace_back(std::move(q));
  return out;
}

struct EnvelopeWorkspace::Impl {
  Series series;
  std::vector<double> samples;
};

EnvelopeWorkspace::EnvelopeWorkspace() : impl(std::make_unique<Impl>()) {}
EnvelopeWorkspace::~EnvelopeWorkspace() = default;

Envelope compute_envelope(const Model& model, const EnvelopeOptions& options) {
  EnvelopeWorkspace workspace;
  return compute_envelope(model, options, workspace);
}

Envelope compute_envelope(const Model& model, const EnvelopeOptions& options, EnvelopeWorkspace& workspace) {
  check_structure(model);
  Envelope env;
  const Plan p = make_plan(model);
  EnvelopeWorkspace::Impl& w = *workspace.impl;
  sample_series(model, p, env, w.series, w.samples);
  const Series& ser = w.series;
  env.quantities = envelope_quantities(model);
  const int n = model.n_axes();

  for (QuantityEnvelope& q : env.quantities) {
    if (q.kind == QuantityKind::roller_radial || q.kind == QuantityKind::roller_axial) continue;
    const int j = q.kind == QuantityKind::drive
                      ? drive_rec(n, q.axis)
                      : centre_rec(q.axis, q.index + (q.kind == QuantityKind::centre_moment ? 3 : 0));
    const double tol = options.tolerance * ser.scale[j] + 1e-12;
    for (const double sign : {1.0, -1.0}) {
      Best best{-kInf, -kInf, 0, 0, {}};
      for (int cs = 0; cs < static_cast<int>(p.cases.size()); ++cs)
        search_affine(p, ser, cs, j, sign, tol, options.max_boxes, env.boxes, best);
      Extreme e{sign * best.value, sign * best.bound, state_at(model, p, best.cs, vertex_x(p, best.v), best.theta)};
      (sign > 0 ? q.max : q.min) = e;
    }
  }

  for (size_t ri = 0; ri < p.roller_axes.size(); ++ri) {
    const int k = p.roller_axes[ri];
    const RollerSystem& sys = model.axes[k].guide;
    GANTRY_THROW_UNLESS(!sys.any_unilateral || !sys.pieces.empty(),
                        fmt::format("the envelope handles at most {} cam followers per axis", kMaxPiecewiseFollowers));
    const std::vector<RollerPiece>& pieces = sys.pieces;
    std::vector<RollerObjective> obj(sys.A.cols());
    for (int cs = 0; cs < static_cast<int>(p.cases.size()); ++cs)
      search_rollers(model, p, ser, cs, static_cast<int>(ri), options.tolerance, options.max_boxes, pieces, obj, env);
    for (QuantityEnvelope& q : env.quantities) {
      if (q.axis != k || (q.kind != QuantityKind::roller_radial && q.kind != QuantityKind::roller_axial)) continue;
      const bool axial = q.kind == QuantityKind::roller_axial;
      for (size_t u = 0; u < sys.roller.size(); ++u) {
        if (sys.roller[u] != q.index || sys.is_axial[u] != axial) continue;
        const RollerObjective& o = obj[u];
        q.max = {o.best_max, std::max(o.bound_max, o.best_max), o.at_max};
        q.min = {o.best_min, std::min(o.bound_min, o.best_min), o.at_min};
        q.lift_off = sys.unilateral[u] && o.best_min <= 1e-9 * std::max(1.0, o.best_max);
      }
    }
  }
  for (const QuantityEnvelope& q : env.quantities) {
    const double scale = std::max({std::abs(q.max.value), std::abs(q.min.value), 1.0});
    const double gap = std::max(q.max.bound - q.max.value, q.min.value - q.min.bound);
    if (gap > 10 * options.tolerance * scale)
      env.warnings.push_back(
          fmt::format("{}: the search left a gap of {:.3g} (bounds {:.6g} .. {:.6g}); raise "
                      "--tolerance or read the bounds",
                      q.name, gap, q.min.bound, q.max.bound));
  }
  warn_questionable(model, env);
  std::sort(env.tips.begin(), env.tips.end(), [](const TipCase& a, const TipCase& b) { return a.axis < b.axis; });
  // warnings once each
  std::sort(env.warnings.begin(), env.warnings.end());
  env.warnings.erase(std::unique(env.warnings.begin(), env.warnings.end()), env.warnings.end());
  return env;
}

Envelope sweep_envelope(const Model& model, const SweepOptions& options) {
  Envelope env;
  env.quantities = envelope_quantities(model);
  for (QuantityEnvelope& q : env.quantities) q.max.value = q.max.bound = -kInf, q.min.value = q.min.bound = kInf;
  const int n = model.n_axes();
  // the values each axis takes: positions or angles on a grid, accelerations -A, 0, +A, rotary
  // speeds -v_max, 0, +v_max
  std::vector<std::vector<double>> qs(n), as(n), vs(n);
  for (int k = 0; k < n; ++k) {
    const Axis& a = model.axes[k];
    const bool rot = a.kind == AxisKind::rotary;
    const double hi = rot ? std::min(a.range_max, a.range_min + kTwoPi) : a.range_max;
    const int pts = a.range_max > a.range_min ? (rot ? options.angles : options.positions) : 1;
    for (int i = 0; i < pts; ++i)
      qs[k].push_back(pts == 1 ? a.range_min : a.range_min + (hi - a.range_min) * i / (pts - 1));
    const double A = std::max(a.a_max, a.d_max);
    as[k] = A > 0 ? std::vector<double>{-A, 0, A} : std::vector<double>{0};
    vs[k] = rot && a.v_max > 0 ? std::vector<double>{-a.v_max, 0, a.v_max} : std::vector<double>{0};
  }
  bool any_payload = false;
  for (const Body& b : model.bodies) any_payload |= b.payload;
  Data data(model);
  State s = State::rest(model);
  std::vector<size_t> idx(3 * n, 0);
  const auto dims = [&](int d) -> const std::vector<double>& {
    return d < n ? qs[d] : d < 2 * n ? as[d - n] : vs[d - 2 * n];
  };
  for (const bool payload : any_payload ? std::vector<bool>{true, false} : std::vector<bool>{true}) {
    std::fill(idx.begin(), idx.end(), 0);
    while (true) {
      for (int k = 0; k < n; ++k) s.q[k] = qs[k][idx[k]], s.a[k] = as[k][idx[n + k]], s.v[k] = vs[k][idx[2 * n + k]];
      s.payload = payload;
      evaluate_loads(model, s, data);
      ++env.evaluations;
      for (QuantityEnvelope& q : env.quantities) {
        const double f = quantity_value(q, data);
        if (f > q.max.value) q.max = {f, f, s};
        if (f < q.min.value) q.min = {f, f, s};
      }
      for (int k = 0; k < n; ++k)
        if (!data.axis[k].balanced &&
            std::none_of(env.tips.begin(), env.tips.end(), [&](const TipCase& t) { return t.axis == k; }))
          env.tips.push_back({k, s});
      int d = 0;
      while (d < 3 * n && ++idx[d] == dims(d).size()) idx[d++] = 0;
      if (d == 3 * n) break;
    }
  }
  for (QuantityEnvelope& q : env.quantities)
    q.lift_off = q.kind == QuantityKind::roller_radial && !model.axes[q.axis].rollers[q.index].bilateral &&
                 q.min.value <= 1e-9 * std::max(1.0, q.max.value);
  return env;
}

}  // namespace gantry
