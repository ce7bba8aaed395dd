#include "gantry/motion/cycle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "../loads/evaluate_x4.hpp"
#include "../loads/unchecked.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/loads/preconditions.hpp"

namespace gantry {

CyclePlan plan_cycle(const Model& model) {
  GANTRY_THROW_UNLESS(model.cycle.has_value(), "the model has no [cycle]");
  const Cycle& c = *model.cycle;
  const size_t n = model.axes.size();
  CyclePlan plan;
  std::vector<double> at = c.start;
  bool holding = c.start_payload;
  double t = 0;
  for (const CycleMove& m : c.moves) {
    CycleStep step;
    step.t0 = t;
    step.from = at;
    step.payload_moving = holding;
    std::vector<double> distance(n, 0.0);
    std::vector<MotionLimits> limits(n);
    for (size_t k = 0; k < n; ++k) {
      const Axis& a = model.axes[k];
      distance[k] = m.to[k] ? *m.to[k] - at[k] : 0.0;
      MotionLimits& l = limits[k];
      l.v_max = m.v_max[k] > 0 ? m.v_max[k] : a.v_max;
      l.a_max = m.a_max[k] > 0 ? m.a_max[k] : a.a_max;
      // a move that lowers its acceleration brakes no harder than it accelerates
      l.d_max = m.a_max[k] > 0 ? std::min(a.d_max, m.a_max[k]) : a.d_max;
      l.jerk = c.profile == ProfileKind::s_curve ? c.jerk[k] : 0.0;
    }
    for (size_t k = 0; k < n; ++k) {
      step.profile.push_back(plan_time_optimal(distance[k], limits[k]));
      step.move_time = std::max(step.move_time, step.profile.back().duration());
    }
    if (c.sync == AxisSync::together)
      for (size_t k = 0; k < n; ++k)
        if (distance[k] != 0) step.profile[k] = plan_with_duration(distance[k], limits[k], step.move_time);
    if (m.payload == PayloadEvent::pick) holding = true;
    if (m.payload == PayloadEvent::place) holding = false;
    step.payload_after = holding;
    step.dwell = m.dwell;
    for (size_t k = 0; k < n; ++k) at[k] += distance[k];
    t += step.move_time + step.dwell;
    plan.steps.push_back(std::move(step));
  }
  plan.duration = t;
  return plan;
}

namespace {

// a plan made by plan_cycle for this model (each step has one profile per axis)
void require_plan_fits(const Model& model, const CyclePlan& plan) {
  GANTRY_THROW_UNLESS(!plan.steps.empty() && std::isfinite(plan.duration) && plan.duration >= 0, "the plan is empty");
  for (const CycleStep& st : plan.steps)
    GANTRY_THROW_UNLESS(st.profile.size() == model.axes.size() && st.from.size() == model.axes.size(),
                        "the plan was made for another model");
}

// As the envelope does (warn_questionable there), over the cycle's samples: drives whose load
// changes sign, cam followers that carry nothing at some instant. least and highest: each
// quantity's least value and the greatest of 0 and its values, over the samples.
void warn_questionable(const Model& model, LoadHistory& h, const std::vector<double>& least,
                       const std::vector<double>& highest) {
  const size_t nq = h.quantities.size();
  std::vector<std::string> lifting(model.axes.size());
  for (size_t j = 0; j < nq; ++j) {
    const QuantityEnvelope& q = h.quantities[j];
    if (q.kind != QuantityKind::drive && q.kind != QuantityKind::roller_radial) continue;
    const double lo = std::min(0.0, least[j]), hi = highest[j];
    const double scale = std::max(hi, -lo);
    if (q.kind == QuantityKind::drive && hi > 1e-9 * scale && lo < -1e-9 * scale)
      h.warnings.push_back(
          fmt::format("{}: the drive reverses during the cycle ({:.1f} to {:.1f} {}): its backlash "
                      "is crossed, expected a preloaded drive or a one-sided load",
                      q.name, lo, hi, q.unit));
    if (q.kind == QuantityKind::roller_radial && !model.axes[q.axis].rollers[q.index].bilateral) {
      if (std::min(hi, least[j]) <= 1e-9 * std::max(hi, 1.0))
        lifting[q.axis] += (lifting[q.axis].empty() ? "" : ", ") + model.axes[q.axis].rollers[q.index].name;
    }
  }
  for (size_t k = 0; k < lifting.size(); ++k)
    if (!lifting[k].empty())
      h.warnings.push_back(
          fmt::format("axis '{}': roller(s) {} lift off during the cycle (load 0 at some instant), "
                      "expected a preloaded guide there",
                      model.axes[k].name, lifting[k]));
}

}  // namespace

namespace {

// cycle_state_at for step st, with t already clamped and the plan checked
void state_in_step(const CycleStep& st, size_t n, double t, State& s) {
  const double local = t - st.t0;
  const bool moving = local < st.move_time;
  for (size_t k = 0; k < n; ++k) {
    const MotionSample m = st.profile[k].sample(local);
    s.q[k] = st.from[k] + m.p;
    s.v[k] = m.v;
    s.a[k] = m.a;
  }
  s.payload = moving ? st.payload_moving : st.payload_after;
}

}  // namespace

namespace {

// Capacity for n values, fresh memory for a long history. Its first touch costs a page fault
// per 4 kB page, about 13 us each on the project's VM (docs/performance.md: 130 ms for the 42 MB
// of 100 000 FP 4 samples, 8 ms with 2 MB pages); so the whole 2 MB pages inside the buffer are
// marked for transparent huge pages before anything touches them. Only a hint: without THP
// (or off Linux) nothing changes.
template <class T>
void reserve_large(std::vector<T>& v, size_t n) {
  if (v.capacity() >= n) return;  // memory of an earlier history, touched already
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t end = begin + n * sizeof(T), first = (begin + huge - 1) & ~(huge - 1);
  if (end > first + huge) madvise(reinterpret_cast<void*>(first), (end - first) & ~(huge - 1), MADV_HUGEPAGE);
#endif
}

// row[j] = *source[j] for the nq quantities, and their running extremes. Two loops on unaliased
// pointers: the gather, then the extremes, which the compiler vectorises (one loop doing both
// reloaded the pointers after every store, at about 11 instructions a quantity).
GANTRY_HOT_CLONES void gather_row(const double* const* __restrict source, size_t nq, double* __restrict row,
                                  double* __restrict least, double* __restrict highest) {
#pragma GCC unroll 4
  for (size_t j = 0; j < nq; ++j) row[j] = *source[j];
  for (size_t j = 0; j < nq; ++j) {
    least[j] = row[j] < least[j] ? row[j] : least[j];
    highest[j] = row[j] > highest[j] ? row[j] : highest[j];
  }
}

#if defined(GANTRY_HAS_LANES4)
const double* lane0(const unchecked::Lanes4& v) { return reinterpret_cast<const double*>(&v); }

// a quantity's least value and the greatest of 0 and its values, a lane per sample
struct Extremes4 {
  unchecked::Lanes4 least, highest;
};
// gather_row for four samples: rows[l * nq + j] = lane l of *source[j], and the running extremes
// kept per lane (merged once the history is made)
GANTRY_HOT_CLONES void scatter_rows(const double* const* __restrict source, size_t nq, double* __restrict rows,
                                    Extremes4* __restrict extremes) {
  for (size_t j = 0; j < nq; ++j) {
    const unchecked::Lanes4 v = unchecked::lanes(source[j]);
    rows[j] = v[0], rows[nq + j] = v[1], rows[2 * nq + j] = v[2], rows[3 * nq + j] = v[3];
    Extremes4& e = extremes[j];
    e.least = v < e.least ? v : e.least;
    e.highest = v > e.highest ? v : e.highest;
  }
}
#endif

}  // namespace

void cycle_state_at(const Model& model, const CyclePlan& plan, double t, State& s) {
  const size_t n = model.axes.size();
  require_plan_fits(model, plan);
  GANTRY_THROW_UNLESS(s.q.size() == n && s.v.size() == n && s.a.size() == n, "the state must be sized for the model");
  GANTRY_THROW_UNLESS(!std::isnan(t), "the time is not a number");
  t = std::clamp(t, 0.0, plan.duration);
  // the last step that starts at or before t
  const auto it = std::upper_bound(plan.steps.begin(), plan.steps.end(), t,
                                   [](double time, const CycleStep& st) { return time < st.t0; });
  state_in_step(it == plan.steps.begin() ? plan.steps.front() : *(it - 1), n, t, s);
}

QuantityStats summarize(const std::vector<double>& t, const double* f, long stride) {
  QuantityStats s;
  const size_t n = t.size();
  if (n == 0) return s;
  GANTRY_THROW_UNLESS(f != nullptr && stride >= 1, "summarize needs the samples and a stride >= 1");
  s.min = s.max = f[0];
  double i1 = 0, i2 = 0, i3 = 0;
  for (size_t i = 0; i < n; ++i) {
    const double v = f[i * stride];
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    if (std::abs(v) > s.peak) s.peak = std::abs(v), s.t_peak = t[i];
    if (i == 0) continue;
    const double u = f[(i - 1) * stride], dt = t[i] - t[i - 1];
    i1 += 0.5 * dt * (u + v);
    i2 += 0.5 * dt * (u * u + v * v);
    i3 += 0.5 * dt * (std::abs(u * u * u) + std::abs(v * v * v));
  }
  const double T = t.back() - t.front();
  if (T > 0) {
    s.mean = i1 / T;
    s.rms = std::sqrt(i2 / T);
    s.cubic_mean = std::cbrt(i3 / T);
  } else {
    s.mean = f[0], s.rms = s.cubic_mean = std::abs(f[0]);
  }
  return s;
}

namespace {

// A tip found in a group of four names the group's first sample; the lanes are evaluated one by
// one (in a fresh workspace, without a warm start) to name the sample that tips.
void refine_tip_samples(const Model& model, LoadHistory& h, const std::vector<char>& in_group) {
  const size_t n = model.axes.size();
  for (size_t k = 0; k < n; ++k) {
    if (!in_group[k]) continue;
    Data data(model);
    State s = State::rest(model);
    const auto first = static_cast<size_t>(h.tip_sample[k]);
    for (size_t i = first; i < first + 4 && i < h.t.size(); ++i) {
      for (size_t j = 0; j < n; ++j) s.q[j] = h.q[i * n + j], s.v[j] = h.v[i * n + j], s.a[j] = h.a[i * n + j];
      s.payload = h.payload[i] != 0;
      evaluate_loads(model, s, data);
      if (!data.axis[k].balanced) {
        h.tip_sample[k] = static_cast<long>(i);
        break;
      }
    }
  }
}

}  // namespace

LoadHistory compute_load_history(const Model& model, const CyclePlan& plan, double rate_Hz) {
  LoadHistory h;
  compute_load_history(model, plan, rate_Hz, h);
  return h;
}

void compute_load_history(const Model& model, const CyclePlan& plan, double rate_Hz, LoadHistory& h) {
  GANTRY_THROW_UNLESS(std::isfinite(rate_Hz) && rate_Hz > 0, "the sampling rate must be positive");
  require_plan_fits(model, plan);
  // emptied, not freed: a history made again in the same object reuses its memory
  for (std::vector<double>* series : {&h.t, &h.q, &h.v, &h.a, &h.friction, &h.values}) series->clear();
  h.payload.clear();
  h.warnings.clear();
  h.quantities = envelope_quantities(model);
  const size_t n = model.axes.size(), nq = h.quantities.size();
  const double dt = 1 / rate_Hz;
  const auto steps = static_cast<long>(std::floor(plan.duration * rate_Hz * (1 + 1e-15)));
  GANTRY_THROW_UNLESS(steps < 50'000'000, "too many samples: lower the rate");
  const bool tail = plan.duration - static_cast<double>(steps) * dt > 1e-12 * std::max(1.0, plan.duration);
  const size_t ns = static_cast<size_t>(steps) + 1 + (tail ? 1 : 0);
  h.t.resize(ns);
  for (long i = 0; i <= steps; ++i) h.t[static_cast<size_t>(i)] = static_cast<double>(i) * dt;
  if (tail) h.t.back() = plan.duration;
  // the per-axis series are sized (and zeroed) once; the quantities, the largest by far, are
  // appended a sample at a time so that their memory is written only once
  for (std::vector<double>* series : {&h.q, &h.v, &h.a, &h.friction}) {
    reserve_large(*series, ns * n);
    series->resize(ns * n);
  }
  h.payload.resize(ns);
  reserve_large(h.values, ns * nq);
  // each quantity's extremes for warn_questionable, kept as the rows are made (in cache) rather
  // than by a second pass over the whole history (42 MB for 100 000 FP 4 samples)
  std::vector<double> least(nq, std::numeric_limits<double>::infinity()), highest(nq, 0.0);
  State s = State::rest(model);
  Data data(model);
  // where each quantity lies in data (quantity_value's switch, resolved once: data's buffers do
  // not move while it is reused)
  std::vector<const double*> source(nq);
  for (size_t j = 0; j < nq; ++j) {
    const QuantityEnvelope& q = h.quantities[j];
    quantity_value(q, data);  // checks the quantity fits data
    const AxisLoads& a = data.axis[static_cast<size_t>(q.axis)];
    switch (q.kind) {
      case QuantityKind::centre_force:
        source[j] = &a.centre_load_W.force[q.index];
        break;
      case QuantityKind::centre_moment:
        source[j] = &a.centre_load_W.moment[q.index];
        break;
      case QuantityKind::drive:
        source[j] = &a.drive;
        break;
      case QuantityKind::roller_radial:
        source[j] = &a.rollers[static_cast<size_t>(q.index)].radial_N;
        break;
      case QuantityKind::roller_axial:
        source[j] = &a.rollers[static_cast<size_t>(q.index)].axial_N;
        break;
    }
  }
  // the first sample at which each axis' rollers cannot hold the load; a group of four records
  // its first sample, refined to the lane below
  h.tip_sample.assign(n, -1);
  std::vector<char> tip_in_group(n, 0);
  // the state of sample i, recorded in the history (q, v, a, payload): the step of each is the
  // last one started, found by walking on rather than searching (as cycle_state_at would,
  // clamped to the cycle)
  size_t step = 0;
  const auto sample_state = [&](size_t i, State& st) {
    const double t = std::clamp(h.t[i], 0.0, plan.duration);
    while (step + 1 < plan.steps.size() && plan.steps[step + 1].t0 <= t) ++step;
    state_in_step(plan.steps[step], n, t, st);
    // data was made for the model and st is sized for it: of evaluate_loads' checks only the
    // state's finiteness is left, done here as the state is copied out (a profile of a huge
    // distance could overflow)
    double* q = &h.q[i * n];
    double* v = &h.v[i * n];
    double* a = &h.a[i * n];
    double poison = 0;  // stays 0 unless a value is infinite or NaN (0 * inf is NaN)
    for (size_t k = 0; k < n; ++k) {
      q[k] = st.q[k], v[k] = st.v[k], a[k] = st.a[k];
      poison += 0 * st.q[k] + 0 * st.v[k] + 0 * st.a[k];
    }
    if (poison != 0) require_state_fits(model, st);  // throws, naming the axis
    h.payload[i] = st.payload;
  };
  // the loads of sample i, one evaluation
  const auto evaluate_one = [&](size_t i, const State& st) {
    unchecked::evaluate_loads(model, st, data);
    double* friction = &h.friction[i * n];
    for (size_t k = 0; k < n; ++k) {
      friction[k] = data.axis[k].friction_N;
      if (!data.axis[k].balanced && h.tip_sample[k] < 0) h.tip_sample[k] = static_cast<long>(i);
    }
    // the row is zeroed by resize, in the cache lines that the gather then fills, rather than
    // copied from a buffer
    h.values.resize(h.values.size() + nq);
    gather_row(source.data(), nq, &h.values[i * nq], least.data(), highest.data());
  };
#if defined(GANTRY_HAS_LANES4)
  // Four samples at a time where they share the payload (all but those around a pick or a
  // place): evaluate_loads_x4, a lane per sample, about twice as fast per sample where it pays
  // off at all (evaluate_x4_pays_off). The rollers'
  // warm start passes between the two evaluations, so that each tries the piece of the sample
  // before it, as one evaluation after another would.
  unchecked::DataX4 data4(model);
  // (the first lane of each quantity's value: a pointer to Lanes4 would lose its alignment as a
  // template argument)
  std::vector<const double*> source4(nq);
  for (size_t j = 0; j < nq; ++j) {
    const QuantityEnvelope& q = h.quantities[j];
    const unchecked::AxisLoadsX4& a = data4.axis[static_cast<size_t>(q.axis)];
    const auto r = static_cast<size_t>(q.index);
    switch (q.kind) {
      case QuantityKind::centre_force:
        source4[j] = lane0(a.centre[r]);
        break;
      case QuantityKind::centre_moment:
        source4[j] = lane0(a.centre[3 + r]);
        break;
      case QuantityKind::drive:
        source4[j] = lane0(a.drive);
        break;
      case QuantityKind::roller_radial:
        source4[j] = lane0(a.rollers[r].radial_N);
        break;
      case QuantityKind::roller_axial:
        source4[j] = lane0(a.rollers[r].axial_N);
        break;
    }
  }
  std::vector<Extremes4> extremes4(
      nq, Extremes4{unchecked::splat(std::numeric_limits<double>::infinity()), unchecked::splat(0)});
  State four[4] = {s, s, s, s};
  const bool by_four = unchecked::evaluate_x4_pays_off();
  size_t i = 0;
  for (; by_four && i + 4 <= ns; i += 4) {
    for (size_t l = 0; l < 4; ++l) sample_state(i + l, four[l]);
    const bool payload = four[0].payload;
    if (four[1].payload != payload || four[2].payload != payload || four[3].payload != payload) {
      for (size_t l = 0; l < 4; ++l) evaluate_one(i + l, four[l]);
      continue;
    }
    for (size_t k = 0; k < n; ++k) {
      unchecked::AxisStateX4& st = data4.state[k];
      st.q = unchecked::Lanes4{four[0].q[k], four[1].q[k], four[2].q[k], four[3].q[k]};
      st.v = unchecked::Lanes4{four[0].v[k], four[1].v[k], four[2].v[k], four[3].v[k]};
      st.a = unchecked::Lanes4{four[0].a[k], four[1].a[k], four[2].a[k], four[3].a[k]};
      data4.axis[k].roller_piece = data.axis[k].roller_piece;
    }
    data4.payload = payload;
    unchecked::evaluate_loads_x4(model, data4);
    for (size_t k = 0; k < n; ++k) {
      const unchecked::AxisLoadsX4& a = data4.axis[k];
      data.axis[k].roller_piece = a.roller_piece;
      if (!a.balanced && h.tip_sample[k] < 0) h.tip_sample[k] = static_cast<long>(i), tip_in_group[k] = 1;
      for (size_t l = 0; l < 4; ++l) h.friction[(i + l) * n + k] = a.friction_N[l];
    }
    h.values.resize(h.values.size() + 4 * nq);
    scatter_rows(source4.data(), nq, &h.values[i * nq], extremes4.data());
  }
  for (size_t j = 0; j < nq; ++j)
    for (int l = 0; l < 4; ++l) {
      least[j] = std::min(least[j], extremes4[j].least[l]);
      highest[j] = std::max(highest[j], extremes4[j].highest[l]);
    }
#else
  size_t i = 0;
#endif
  for (; i < ns; ++i) {
    sample_state(i, s);
    evaluate_one(i, s);
  }
  warn_questionable(model, h, least, highest);
  refine_tip_samples(model, h, tip_in_group);
  for (size_t k = 0; k < n; ++k)
    if (h.tip_sample[k] >= 0)
      h.warnings.push_back(
          fmt::format("the rollers of axis '{}' cannot hold the load somewhere in the cycle (the "
                      "member tips): their loads there are not valid",
                      model.axes[k].name));
}

}  // namespace gantry
