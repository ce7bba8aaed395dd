#include "gantry/motion/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gantry {
namespace {

void check_limits(const MotionLimits& limits) {
  const auto check_positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0))
      throw std::invalid_argument(fmt::format("motion limits: {} must be finite and > 0, got {}", name, value));
  };
  check_positive(limits.v_max, "v_max");
  check_positive(limits.a_max, "a_max");
  check_positive(limits.d_max, "d_max");
  if (!(std::isfinite(limits.jerk) && limits.jerk >= 0))
    throw std::invalid_argument(
        fmt::format("motion limits: jerk must be finite and >= 0 (0 for a trapezoid), got {}", limits.jerk));
}

void check_distance(double distance) {
  if (!std::isfinite(distance))
    throw std::invalid_argument(fmt::format("motion profile: distance must be finite, got {}", distance));
}

// Time to go from rest to v (or, by time reversal, from v to rest) with acceleration limit a and
// jerk j. Below v = a^2/j the jerk ramps meet before reaching a: the acceleration is a triangle.
double phase_time(double v, double a, double j) {
  if (j == 0) return v / a;
  if (v * j >= a * a) return v / a + a / j;
  return 2 * std::sqrt(v / j);
}

// Distance of the acceleration and braking phases peaking at v, without cruise. Every phase shape
// here has a velocity curve point-symmetric about (T/2, v/2), so it covers v T / 2.
double ramps_distance(double v, const MotionLimits& limits) {
  return 0.5 * v * (phase_time(v, limits.a_max, limits.jerk) + phase_time(v, limits.d_max, limits.jerk));
}

// Time of the move cruising at v when the cruise covers what the ramps leave of the distance. It
// decreases strictly with v up to the reachable peak, because the ramp distance grows no faster
// than v^2 (so d/dv [(D - ramps)/v] outweighs the longer ramps while ramps < D).
double move_time(double distance, double v, const MotionLimits& limits) {
  return distance / v + 0.5 * (phase_time(v, limits.a_max, limits.jerk) + phase_time(v, limits.d_max, limits.jerk));
}

struct Piece {
  double dt, v0, a0, jerk;
};

// The constant-jerk pieces of the acceleration from rest to v (braking = false) or of the braking
// from v to rest (braking = true, the time reverse with the signs of a and jerk flipped). Start
// velocities and accelerations are the closed-form ones, so each piece begins exactly on the curve
// and no rounding is carried from the pieces before it.
int phase_pieces(double v, double a, double j, bool braking, std::array<Piece, 3>& out) {
  const double s = braking ? -1 : 1;
  const auto v_at = [&](double v_accel) { return braking ? v - v_accel : v_accel; };  // accel-phase v -> actual
  if (j == 0) {
    out[0] = {v / a, v_at(0), s * a, 0};
    return 1;
  }
  if (v * j >= a * a) {
    const double tj = a / j, v_ramp = 0.5 * a * tj;
    out[0] = {tj, v_at(0), 0, s * j};
    out[1] = {v / a - tj, v_at(v_ramp), s * a, 0};
    out[2] = {tj, v_at(v - v_ramp), s * a, -s * j};
    return 3;
  }
  const double tj = std::sqrt(v / j);
  out[0] = {tj, v_at(0), 0, s * j};
  out[1] = {tj, v_at(0.5 * v), s * j * tj, -s * j};
  return 2;
}

}  // namespace

Profile1D::Profile1D(double distance, double cruise_velocity, double cruise_time, const MotionLimits& limits)
    : distance_(distance), peak_velocity_(distance < 0 ? -cruise_velocity : cruise_velocity) {
  // Built for |distance| and mirrored by scaling every coefficient, which is exact in floating point.
  const double sign = distance < 0 ? -1 : 1;
  const double D = std::abs(distance), v = cruise_velocity;
  n_segments_ = 0;
  double t = 0;
  const auto append = [&](double dt, double p0, double v0, double a0, double jerk) {
    if (!(dt > 0)) return;  // e.g. no constant-acceleration hold exactly at v = a^2/j
    segments_[n_segments_++] = {t, sign * p0, sign * v0, sign * a0, sign * jerk};
    t += dt;
  };
  const auto append_phase = [&](double p_start, double a, bool braking) {
    std::array<Piece, 3> pieces;
    const int n = phase_pieces(v, a, limits.jerk, braking, pieces);
    double p = p_start;
    for (int i = 0; i < n; ++i) {
      const Piece& q = pieces[i];
      append(q.dt, p, q.v0, q.a0, q.jerk);
      p += q.dt * (q.v0 + q.dt * (0.5 * q.a0 + q.dt * q.jerk / 6));
    }
  };
  const double t_accel = phase_time(v, limits.a_max, limits.jerk);
  const double t_brake = phase_time(v, limits.d_max, limits.jerk);
  append_phase(0, limits.a_max, false);
  append(cruise_time, 0.5 * v * t_accel, v, 0, 0);
  // Anchored at the end so that the move lands on the distance up to the rounding of one phase only.
  append_phase(D - 0.5 * v * t_brake, limits.d_max, true);
  duration_ = t;
}

Profile1D plan_time_optimal(double distance, const MotionLimits& limits) {
  check_limits(limits);
  check_distance(distance);
  if (distance == 0) return Profile1D{};
  const double D = std::abs(distance);
  double v = limits.v_max;
  double ramps = ramps_distance(v, limits);
  if (ramps > D) {
    // Too short to reach v_max. The ramp distance is strictly increasing in the peak, so bisect to
    // adjacent doubles (a closed form exists for each combination of phase shapes, but the mixed ones
    // are quartics and the case analysis would be longer than this loop). Keeping the side that does
    // not overshoot leaves a sub-rounding gap that a non-negative cruise closes exactly.
    double lo = 0, hi = v;
    for (;;) {
      const double mid = lo + 0.5 * (hi - lo);
      if (mid <= lo || mid >= hi) break;
      (ramps_distance(mid, limits) <= D ? lo : hi) = mid;
    }
    v = lo;
    ramps = ramps_distance(v, limits);
  }
  return Profile1D(distance, v, (D - ramps) / v, limits);
}

Profile1D plan_with_duration(double distance, const MotionLimits& limits, double duration) {
  check_limits(limits);
  check_distance(distance);
  if (!(std::isfinite(duration) && duration >= 0))
    throw std::invalid_argument(fmt::format("plan_with_duration: duration must be finite and >= 0, got {}", duration));
  if (distance == 0) {
    Profile1D rest;
    rest.duration_ = duration;
    return rest;
  }
  const Profile1D fastest = plan_time_optimal(distance, limits);
  const double t_min = fastest.duration();
  if (duration < t_min * (1 - 1e-12))
    throw std::invalid_argument(
        fmt::format("plan_with_duration: duration {} s is shorter than the time-optimal {} s for distance {}", duration,
                    t_min, distance));
  if (duration <= t_min) return fastest;

  // Bracket: at the mean velocity D/T the ramps add time on top of T; at the time-optimal peak the
  // move is no longer than T. Bisect to adjacent doubles on the monotone move time.
  const double D = std::abs(distance);
  double lo = D / duration, hi = std::abs(fastest.peak_velocity());
  for (;;) {
    const double mid = lo + 0.5 * (hi - lo);
    if (mid <= lo || mid >= hi) break;
    (move_time(D, mid, limits) > duration ? lo : hi) = mid;
  }
  // The cruise is set from the duration, so the end position misses by v (T - move_time(v)): take
  // the endpoint with the smaller miss, a few ulps of the distance at most.
  const double v =
      std::abs(move_time(D, lo, limits) - duration) < std::abs(move_time(D, hi, limits) - duration) ? lo : hi;
  const double ramps_time = phase_time(v, limits.a_max, limits.jerk) + phase_time(v, limits.d_max, limits.jerk);
  Profile1D stretched(distance, v, std::max(0.0, duration - ramps_time), limits);
  stretched.duration_ = duration;  // not the rounded sum of the segment times
  return stretched;
}

}  // namespace gantry
