#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "search.hpp"

namespace gantry::envelope_detail {

// One function, long on purpose: the box evaluation (a lambda) and the best-first loop share the
// phases, gradients and curvature bounds of the current box, which they would otherwise pass
// around as eight buffers.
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

}  // namespace gantry::envelope_detail
