#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gantry/core/error.hpp"
#include "search.hpp"

namespace gantry::envelope_detail {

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
  p.share_first.assign(n, -1);
  for (int k = 0; k < n; ++k)
    if (model.axes[k].kind == AxisKind::linear && model.axes[k].drive.count > 1) {
      p.share_first[k] = p.n_rec;
      p.n_rec += model.axes[k].drive.count;
    }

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

}  // namespace gantry::envelope_detail
