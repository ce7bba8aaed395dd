#include "gantry/motion/profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace gantry {
namespace {

// ---- Independent closed forms (kinematics summed piece by piece, not the module's shortcuts) ----

// Distance of a jerk-limited phase from rest to v: integrate each constant-jerk piece explicitly.
double jerk_phase_distance(double v, double a, double j) {
  if (v * j >= a * a) {  // jerk up for a/j, hold a, jerk down for a/j
    const double tj = a / j, th = v / a - a / j;
    const double v1 = j * tj * tj / 2, v2 = v1 + a * th;
    return j * tj * tj * tj / 6 + (v1 * th + a * th * th / 2) + (v2 * tj + a * tj * tj / 2 - j * tj * tj * tj / 6);
  }
  const double tj = std::sqrt(v / j), ap = j * tj;  // triangular acceleration peaking at ap
  const double v1 = j * tj * tj / 2;
  return j * tj * tj * tj / 6 + (v1 * tj + ap * tj * tj / 2 - j * tj * tj * tj / 6);
}

double jerk_phase_time(double v, double a, double j) {
  return v * j >= a * a ? 2 * (a / j) + (v / a - a / j) : 2 * std::sqrt(v / j);
}

// ---- Numerical checks on a fine sample ----

constexpr int kSamples = 100000;  // even, for Simpson

// Composite Simpson of v over [0, T].
double simpson_of_velocity(const Profile1D& profile) {
  const double T = profile.duration(), h = T / kSamples;
  double sum = profile.sample(0).v + profile.sample(T).v;
  for (int k = 1; k < kSamples; ++k) sum += (k % 2 ? 4 : 2) * profile.sample(k * h).v;
  return sum * h / 3;
}

// Checks everything a rest-to-rest profile must satisfy, with tolerances derived from the step:
// mean-value bounds on finite differences, trapezoid-rule consistency between p, v and a, Simpson.
void expect_valid_profile(const Profile1D& profile, double distance, const MotionLimits& lim) {
  const double T = profile.duration(), dt = T / kSamples, D = std::abs(distance);
  const double sign = distance < 0 ? -1 : 1;
  const double round_p = 8 * std::numeric_limits<double>::epsilon() * std::max(D, 1.0);
  const double a_hi = std::max(lim.a_max, lim.d_max);
  ASSERT_GT(T, 0);

  const MotionSample end = profile.sample(T);
  EXPECT_EQ(end.p, distance);
  EXPECT_EQ(end.v, 0);
  EXPECT_EQ(end.a, 0);
  // the last polynomial piece itself lands on the distance (no jump at the clamp)
  EXPECT_NEAR(profile.sample(std::nextafter(T, 0.0)).p, distance, round_p + lim.v_max * T * 1e-15);

  double v_abs_max = 0, a_min = 0, a_max = 0;
  MotionSample prev = profile.sample(0);
  for (int k = 1; k <= kSamples; ++k) {
    // mirror into the positive direction so that the bounds read the same for both signs
    MotionSample s = profile.sample(k * dt);
    s = {sign * s.p, sign * s.v, sign * s.a};
    v_abs_max = std::max(v_abs_max, std::abs(s.v));
    a_min = std::min(a_min, s.a);
    a_max = std::max(a_max, s.a);

    const double fd_v = (s.p - prev.p) / dt;  // a mean of v, so within the range of v
    const double fd_a = (s.v - prev.v) / dt;  // a mean of a
    ASSERT_GE(fd_v, -round_p / dt) << "moved backwards at t=" << k * dt;
    ASSERT_LE(fd_v, lim.v_max * (1 + 1e-12) + round_p / dt) << "t=" << k * dt;
    ASSERT_GE(fd_a, -lim.d_max * (1 + 1e-9)) << "t=" << k * dt;
    ASSERT_LE(fd_a, lim.a_max * (1 + 1e-9)) << "t=" << k * dt;
    // p is the integral of v: trapezoid rule error is dt^3 |jerk| / 12 inside a piece, dt^2 |jump in a|
    // at most across a trapezoid's acceleration step
    const double p_tol = (lim.jerk > 0 ? dt * dt * dt * lim.jerk : dt * dt * 2 * a_hi) + 2 * round_p;
    ASSERT_NEAR(s.p - prev.p, dt * (s.v + prev.v) / 2, p_tol) << "t=" << k * dt;
    if (lim.jerk > 0 && k > 1) {  // the sample at 0 is the clamp's rest, a(0+) is 0 anyway
      const double fd_j = (s.a - prev.a) / dt;
      ASSERT_LE(std::abs(fd_j), lim.jerk * (1 + 1e-9)) << "t=" << k * dt;
      // v is the integral of a, exactly linear inside a piece: error only at a jerk change
      ASSERT_NEAR(s.v - prev.v, dt * (s.a + prev.a) / 2, dt * dt * lim.jerk + 1e-15 * lim.v_max) << "t=" << k * dt;
    }
    prev = s;
  }
  EXPECT_LE(v_abs_max, lim.v_max * (1 + 1e-15));
  EXPECT_NEAR(v_abs_max, std::abs(profile.peak_velocity()), lim.v_max * 1e-9 + a_hi * dt);
  EXPECT_GE(a_min, -lim.d_max * (1 + 1e-15));
  EXPECT_LE(a_max, lim.a_max * (1 + 1e-15));

  // Simpson is exact for cubics; the error comes from the <= 7 joints between pieces, where v'
  // (trapezoid) or v'' (S-curve) jumps: O(h^2 |jump a|) resp. O(h^3 jerk) each.
  const double h = T / kSamples;
  const double simpson_tol =
      (lim.jerk > 0 ? 8 * 2 * lim.jerk * h * h * h : 8 * 2 * a_hi * h * h) + 1e-13 * std::max(D, 1e-300);
  EXPECT_NEAR(simpson_of_velocity(profile), distance, simpson_tol);
}

struct Case {
  std::string name;
  double distance;
  MotionLimits limits;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"TrapezoidCruise", 1.0, {0.5, 2, 1, 0}},
      {"TrapezoidTriangle", 0.1, {1, 2, 1, 0}},
      {"SCurveFull", 1.0, {0.5, 2, 2, 20}},
      {"SCurveAsymmetric", 1.0, {0.5, 2, 1, 10}},
      {"SCurveAccelNotReached", 1.0, {0.5, 10, 10, 20}},
      {"SCurveShortTriangular", 0.01, {1, 10, 10, 20}},
      {"SCurveShortMixed", 0.25, {1, 1, 5, 10}},
      {"RotaryNegative", -1.5 * std::numbers::pi, {2, 8, 4, 40}},
      {"Long", 1500, {3, 5, 5, 50}},
      {"Tiny", 1e-6, {1, 2, 1, 100}},
      {"TinyTrapezoidNegative", -1e-6, {1, 2, 1, 0}},
  };
  return all;
}

class ProfileProperties : public ::testing::TestWithParam<Case> {};

TEST_P(ProfileProperties, TimeOptimalIsAValidRestToRestMove) {
  const Case& c = GetParam();
  const Profile1D profile = plan_time_optimal(c.distance, c.limits);
  EXPECT_EQ(profile.distance(), c.distance);
  EXPECT_LE(profile.segment_count(), Profile1D::kMaxSegments);
  expect_valid_profile(profile, c.distance, c.limits);
}

TEST_P(ProfileProperties, StretchedIsAValidRestToRestMoveOfExactDuration) {
  const Case& c = GetParam();
  const double T = 1.7 * plan_time_optimal(c.distance, c.limits).duration();
  const Profile1D profile = plan_with_duration(c.distance, c.limits, T);
  EXPECT_EQ(profile.duration(), T);
  EXPECT_EQ(profile.distance(), c.distance);
  expect_valid_profile(profile, c.distance, c.limits);
}

TEST_P(ProfileProperties, NegativeDistanceMirrors) {
  const Case& c = GetParam();
  const Profile1D fwd = plan_time_optimal(c.distance, c.limits);
  const Profile1D back = plan_time_optimal(-c.distance, c.limits);
  EXPECT_EQ(back.duration(), fwd.duration());
  EXPECT_EQ(back.peak_velocity(), -fwd.peak_velocity());
  for (int k = -5; k <= 1005; ++k) {
    const double t = k * fwd.duration() / 1000;
    const MotionSample f = fwd.sample(t), b = back.sample(t);
    ASSERT_EQ(b.p, -f.p) << t;
    ASSERT_EQ(b.v, -f.v) << t;
    ASSERT_EQ(b.a, -f.a) << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Motion, ProfileProperties, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return param_info.param.name; });

// ---- Time-optimal against closed forms ----

TEST(TimeOptimal, TrapezoidWithCruise) {
  const double D = 1, v = 0.5, a = 2, d = 1;
  const Profile1D p = plan_time_optimal(D, {v, a, d, 0});
  EXPECT_NEAR(p.duration(), D / v + v / (2 * a) + v / (2 * d), 1e-15);  // 2.375
  EXPECT_EQ(p.peak_velocity(), v);
  EXPECT_EQ(p.segment_count(), 3);
  const double t1 = v / a, t2 = p.duration() - v / d;  // end of acceleration, start of braking
  EXPECT_NEAR(p.sample(t1).p, v * v / (2 * a), 1e-15);
  EXPECT_NEAR(p.sample(t1).v, v, 1e-15);
  EXPECT_NEAR(p.sample(t2).p, D - v * v / (2 * d), 1e-15);
  EXPECT_EQ(p.sample(0.5 * t1).a, a);
  EXPECT_EQ(p.sample(0.5 * (t1 + t2)).a, 0);
  EXPECT_EQ(p.sample(t2 + 0.1).a, -d);
  EXPECT_NEAR(p.sample(t2 + 0.1).v, v - d * 0.1, 1e-15);
}

TEST(TimeOptimal, TrapezoidTriangle) {
  const double D = 0.1, a = 2, d = 1;
  const Profile1D p = plan_time_optimal(D, {1, a, d, 0});
  const double vp = std::sqrt(2 * D * a * d / (a + d));
  EXPECT_NEAR(p.peak_velocity(), vp, 1e-15 * vp);
  EXPECT_NEAR(p.duration(), vp / a + vp / d, 1e-15);
  EXPECT_NEAR(p.sample(vp / a).p, vp * vp / (2 * a), 1e-15);
  EXPECT_NEAR(p.sample(vp / a).v, vp, 1e-15);
}

TEST(TimeOptimal, SCurveSymmetricReachingAccelAndVelocity) {
  const double D = 1, v = 0.5, a = 2, j = 20;
  const Profile1D p = plan_time_optimal(D, {v, a, a, j});
  EXPECT_NEAR(p.duration(), D / v + v / a + a / j, 1e-15);  // 2.35
  EXPECT_EQ(p.peak_velocity(), v);
  EXPECT_EQ(p.segment_count(), 7);
  const double tj = a / j;
  EXPECT_NEAR(p.sample(tj).v, a * a / (2 * j), 1e-15);
  EXPECT_NEAR(p.sample(tj).p, j * tj * tj * tj / 6, 1e-15);
  EXPECT_NEAR(p.sample(0.5 * v / a).a, a, 1e-15);  // inside the acceleration hold [a/j, v/a]
  EXPECT_NEAR(p.sample(v / a + a / j).v, v, 1e-15);
  EXPECT_NEAR(p.sample(v / a + a / j).p, jerk_phase_distance(v, a, j), 1e-15);
  EXPECT_NEAR(p.sample(p.duration() - tj / 2).a, -a / 2, 1e-13);  // last jerk ramp, half-way back to 0
}

TEST(TimeOptimal, SCurveAccelNotReached) {
  const double D = 1, v = 0.5, a = 10, j = 20;  // a^2/j = 5 > v
  const Profile1D p = plan_time_optimal(D, {v, a, a, j});
  EXPECT_NEAR(p.duration(), D / v + 2 * std::sqrt(v / j), 1e-15);
  EXPECT_EQ(p.segment_count(), 5);
  const double tj = std::sqrt(v / j);
  EXPECT_NEAR(p.sample(tj).a, std::sqrt(v * j), 1e-14);  // the acceleration peak
  EXPECT_NEAR(p.sample(tj).v, v / 2, 1e-15);
  EXPECT_NEAR(p.sample(2 * tj).v, v, 1e-15);
}

TEST(TimeOptimal, SCurveAsymmetricWithCruise) {
  const double D = 1, v = 0.5, a = 2, d = 1, j = 10;
  const Profile1D p = plan_time_optimal(D, {v, a, d, j});
  const double ta = jerk_phase_time(v, a, j), td = jerk_phase_time(v, d, j);
  const double cruise = (D - jerk_phase_distance(v, a, j) - jerk_phase_distance(v, d, j)) / v;
  EXPECT_NEAR(p.duration(), ta + cruise + td, 1e-15);
  EXPECT_NEAR(p.duration(), D / v + (v / a + a / j + v / d + d / j) / 2, 1e-15);  // 2.525
  EXPECT_NEAR(p.sample(ta).v, v, 1e-15);
  EXPECT_NEAR(p.sample(ta + cruise).p, D - jerk_phase_distance(v, d, j), 1e-15);
}

TEST(TimeOptimal, SCurveShortTriangularAcceleration) {
  // both phases triangular: D = 2 V sqrt(V/j)
  const double D = 0.01, a = 10, j = 20;
  const Profile1D p = plan_time_optimal(D, {1, a, a, j});
  const double V = std::cbrt(D * D * j / 4);
  ASSERT_LT(V * j, a * a);
  EXPECT_NEAR(p.peak_velocity(), V, 1e-14 * V);
  EXPECT_NEAR(p.duration(), 4 * std::sqrt(V / j), 1e-14);
  EXPECT_GE(p.segment_count(), 4);  // plus, maybe, the cruise that closes the sub-rounding gap
  EXPECT_LE(p.segment_count(), 5);
}

TEST(TimeOptimal, SCurveShortReachingAccel) {
  // symmetric, a reached, no cruise: D = V (V/a + a/j), a quadratic in V
  const double D = 0.15, a = 2, j = 20;
  const Profile1D p = plan_time_optimal(D, {1, a, a, j});
  const double V = 0.5 * a * (-a / j + std::sqrt(a * a / (j * j) + 4 * D / a));
  ASSERT_GT(V * j, a * a);
  EXPECT_NEAR(p.peak_velocity(), V, 1e-14 * V);
  EXPECT_NEAR(p.duration(), 2 * (V / a + a / j), 1e-14);
}

TEST(TimeOptimal, SCurveShortMixedSatisfiesTheDistanceEquation) {
  // acceleration reaches a_max, braking is triangular: a quartic in sqrt(V), checked by its residual
  const double D = 0.25, a = 1, d = 5, j = 10;
  const Profile1D p = plan_time_optimal(D, {1, a, d, j});
  const double V = p.peak_velocity();
  ASSERT_GT(V * j, a * a);
  ASSERT_LT(V * j, d * d);
  EXPECT_NEAR(jerk_phase_distance(V, a, j) + jerk_phase_distance(V, d, j), D, 1e-15);
  EXPECT_NEAR(p.duration(), jerk_phase_time(V, a, j) + jerk_phase_time(V, d, j), 1e-14);
}

TEST(TimeOptimal, LargeJerkTendsToTrapezoidByTheRampTime) {
  // with a cruise, each jerk ramp pair adds a/j (resp. d/j) and shortens nothing else by half of it
  const double D = 1, v = 0.5, a = 2, d = 1;
  const double t_trap = plan_time_optimal(D, {v, a, d, 0}).duration();
  for (double j : {10.0, 1e3, 1e8}) {
    EXPECT_NEAR(plan_time_optimal(D, {v, a, d, j}).duration() - t_trap, (a + d) / (2 * j), 1e-14) << j;
  }
}

TEST(TimeOptimal, ContinuousAcrossTheCruiseThreshold) {
  const MotionLimits lim{0.5, 2, 1, 10};
  const double D0 = jerk_phase_distance(0.5, 2, 10) + jerk_phase_distance(0.5, 1, 10);  // just reaches v_max
  const double t0 = jerk_phase_time(0.5, 2, 10) + jerk_phase_time(0.5, 1, 10);
  for (double f : {1 - 1e-9, 1.0, 1 + 1e-9}) {
    const Profile1D p = plan_time_optimal(D0 * f, lim);
    EXPECT_NEAR(p.duration(), t0, 1e-8) << f;
    EXPECT_NEAR(p.peak_velocity(), 0.5, 1e-8) << f;
    EXPECT_LE(p.peak_velocity(), 0.5) << f;
  }
}

TEST(TimeOptimal, ZeroDistanceIsAtRest) {
  const Profile1D p = plan_time_optimal(0, {1, 1, 1, 1});
  EXPECT_EQ(p.duration(), 0);
  EXPECT_EQ(p.distance(), 0);
  EXPECT_EQ(p.peak_velocity(), 0);
  for (double t : {-1.0, 0.0, 1.0}) {
    const MotionSample s = p.sample(t);
    EXPECT_EQ(s.p, 0);
    EXPECT_EQ(s.v, 0);
    EXPECT_EQ(s.a, 0);
  }
}

TEST(Sample, ClampsOutsideTheMoveAndPropagatesNaN) {
  const Profile1D p = plan_time_optimal(-2, {1, 2, 3, 30});
  const MotionSample before = p.sample(-1), after = p.sample(p.duration() + 1);
  EXPECT_EQ(before.p, 0);
  EXPECT_EQ(before.v, 0);
  EXPECT_EQ(before.a, 0);
  EXPECT_EQ(after.p, -2);
  EXPECT_EQ(after.v, 0);
  EXPECT_EQ(after.a, 0);
  EXPECT_TRUE(std::isnan(p.sample(std::numeric_limits<double>::quiet_NaN()).p));
  const Profile1D rest;  // default: at rest, zero duration
  EXPECT_EQ(rest.sample(3).p, 0);
}

// ---- Stretched to a duration ----

TEST(WithDuration, TrapezoidClosedForm) {
  // T = D/V + c V, c = 1/(2a) + 1/(2d): the smaller root of c V^2 - T V + D = 0
  const double D = 1, a = 2, d = 1, T = 4;
  const MotionLimits lim{0.5, a, d, 0};
  const Profile1D p = plan_with_duration(D, lim, T);
  const double c = 1 / (2 * a) + 1 / (2 * d);
  const double V = 2 * D / (T + std::sqrt(T * T - 4 * c * D));
  EXPECT_EQ(p.duration(), T);
  EXPECT_NEAR(p.peak_velocity(), V, 1e-15);
  EXPECT_EQ(p.sample(0.5 * V / a).a, a);  // the acceleration stays at its limit
  EXPECT_EQ(p.sample(T - 0.5 * V / d).a, -d);
  EXPECT_NEAR(p.sample(V / a).p, V * V / (2 * a), 1e-15);
}

TEST(WithDuration, SCurveClosedForm) {
  // both phases still reach their accelerations: T = D/V + c V + (a + d)/(2j), again a quadratic
  const double D = 1, a = 2, d = 1, j = 10, T = 2.7;
  const Profile1D p = plan_with_duration(D, {0.5, a, d, j}, T);
  const double c = 1 / (2 * a) + 1 / (2 * d), Tr = T - (a + d) / (2 * j);
  const double V = 2 * D / (Tr + std::sqrt(Tr * Tr - 4 * c * D));
  ASSERT_GT(V * j, a * a);
  EXPECT_EQ(p.duration(), T);
  EXPECT_NEAR(p.peak_velocity(), V, 1e-15);
  // the holds at the acceleration limits span [a/j, V/a] and [T - V/d, T - d/j]
  EXPECT_NEAR(p.sample(0.5 * (a / j + V / a)).a, a, 1e-15);
  EXPECT_NEAR(p.sample(T - 0.5 * (V / d + d / j)).a, -d, 1e-15);
}

TEST(WithDuration, LongDurationMakesTriangularAcceleration) {
  // symmetric, V < a^2/j: T = D/V + 2 sqrt(V/j) (cubic in sqrt V), checked by its residual
  const double D = 1, a = 2, j = 20, T = 20;
  const Profile1D p = plan_with_duration(D, {0.5, a, a, j}, T);
  const double V = p.peak_velocity();
  ASSERT_LT(V * j, a * a);
  EXPECT_NEAR(D / V + 2 * std::sqrt(V / j), T, 1e-14 * T);
  EXPECT_NEAR(p.sample(std::sqrt(V / j)).a, std::sqrt(V * j), 1e-13);
}

TEST(WithDuration, AxesMovingTogetherFinishTogether) {
  const std::vector<std::pair<double, MotionLimits>> axes = {
      {1.2, {0.8, 2, 2, 20}}, {-0.3, {0.5, 1, 3, 0}}, {2.5, {1.5, 4, 2, 40}}, {0.0, {1, 1, 1, 1}}};
  double T = 0;
  for (const auto& [D, lim] : axes) T = std::max(T, plan_time_optimal(D, lim).duration());
  for (const auto& [D, lim] : axes) {
    const Profile1D p = plan_with_duration(D, lim, T);
    EXPECT_EQ(p.duration(), T);
    EXPECT_EQ(p.sample(T).p, D);
    EXPECT_NEAR(p.sample(std::nextafter(T, 0.0)).p, D, 1e-14);
    EXPECT_NEAR(p.sample(0.999 * T).p, D, 1e-2 * std::abs(D));
  }
}

TEST(WithDuration, AtTheOptimumIsTheOptimum) {
  const MotionLimits lim{0.5, 2, 1, 10};
  const Profile1D fastest = plan_time_optimal(0.3, lim);
  const double t = fastest.duration();
  for (double T : {t, t * (1 - 1e-13), t * (1 + 1e-15)}) {
    const Profile1D p = plan_with_duration(0.3, lim, T);
    EXPECT_NEAR(p.duration(), t, 1e-13 * t) << T;
    EXPECT_NEAR(p.peak_velocity(), fastest.peak_velocity(), 1e-12) << T;
    EXPECT_NEAR(p.sample(0.4 * t).p, fastest.sample(0.4 * t).p, 1e-12) << T;
  }
  EXPECT_THROW(plan_with_duration(0.3, lim, t * (1 - 1e-10)), std::invalid_argument);
}

TEST(WithDuration, ZeroDistanceWaitsAtRest) {
  const Profile1D p = plan_with_duration(0, {1, 1, 1, 0}, 3);
  EXPECT_EQ(p.duration(), 3);
  EXPECT_EQ(p.peak_velocity(), 0);
  for (double t : {-1.0, 0.0, 1.5, 3.0, 4.0}) {
    EXPECT_EQ(p.sample(t).p, 0);
    EXPECT_EQ(p.sample(t).v, 0);
  }
}

TEST(WithDuration, NegativeDistanceMirrors) {
  const MotionLimits lim{0.5, 2, 1, 10};
  const Profile1D fwd = plan_with_duration(0.7, lim, 4), back = plan_with_duration(-0.7, lim, 4);
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.04 * k;
    EXPECT_EQ(back.sample(t).p, -fwd.sample(t).p);
    EXPECT_EQ(back.sample(t).v, -fwd.sample(t).v);
  }
}

// ---- Bad arguments ----

void expect_invalid(const std::function<void()>& call, const std::string& mentions) {
  try {
    call();
    ADD_FAILURE() << "no exception, expected one mentioning " << mentions;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
  }
}

TEST(BadArguments, Throw) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const MotionLimits ok{1, 2, 3, 4};
  for (double bad : {0.0, -1.0, nan, inf}) {
    MotionLimits l = ok;
    l.v_max = bad;
    expect_invalid([&] { plan_time_optimal(1, l); }, "v_max");
    expect_invalid([&] { plan_with_duration(1, l, 10); }, "v_max");
    l = ok;
    l.a_max = bad;
    expect_invalid([&] { plan_time_optimal(1, l); }, "a_max");
    l = ok;
    l.d_max = bad;
    expect_invalid([&] { plan_time_optimal(1, l); }, "d_max");
  }
  for (double bad : {-1.0, nan, inf}) {
    MotionLimits l = ok;
    l.jerk = bad;
    expect_invalid([&] { plan_time_optimal(1, l); }, "jerk");
  }
  MotionLimits zero_limits;  // all zero, even for a zero distance
  expect_invalid([&] { plan_time_optimal(0, zero_limits); }, "v_max");
  for (double bad : {nan, inf, -inf}) {
    expect_invalid([&] { plan_time_optimal(bad, ok); }, "distance");
    expect_invalid([&] { plan_with_duration(bad, ok, 10); }, "distance");
    expect_invalid([&] { plan_with_duration(1, ok, bad); }, "duration");
  }
  expect_invalid([&] { plan_with_duration(0, ok, -1); }, "duration");
  expect_invalid([&] { plan_with_duration(1, ok, 0.5 * plan_time_optimal(1, ok).duration()); }, "shorter");
}

}  // namespace
}  // namespace gantry
