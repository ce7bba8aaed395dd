#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gantry/loads/envelope.hpp"
#include "gantry/loads/evaluate.hpp"

namespace gantry {
namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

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
