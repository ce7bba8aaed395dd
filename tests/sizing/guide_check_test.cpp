// The guide check by hand: a carriage of mass m on four cam followers at the corners of a
// rectangle, its mass centre at the calculus centre, so that every roller carries m g / 4 at any
// acceleration along the axis (the drive takes the inertia). Then the static safety is
// C0 / (m g / 4), the equivalent load over any cycle is fw m g / 4, and the life is
// (C / (fw m g / 4))^(10/3) 10^6 pi D of travel, in hours at the cycle's travel per cycle time.
#include "gantry/sizing/guide_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sizing_fixture.hpp"

namespace gantry {
namespace {

// four cam followers at (+-300, +-100) mm under the carriage, pushing up, with axial loads along Y
std::string roller(const char* name, const char* x, const char* y) {
  return std::string("[[axis.roller]]\nname = \"") + name + "\"\nat = [\"" + x + " mm\", \"" + y +
         " mm\", \"0 mm\"]\nradial = [0, 0, 1]\naxial = [0, 1, 0]\n";
}

testing::SizingCase carriage() {
  return testing::SizingCase(std::string(testing::kSlideAxis) + roller("T1", "300", "100") +
                             roller("T2", "-300", "100") + roller("T3", "-300", "-100") + roller("T4", "300", "-100") +
                             testing::kSlideBodyAndCycle);
}

const ComponentCheck& check(const ComponentVerdict& v, const std::string& name) {
  for (const ComponentCheck& c : v.checks)
    if (c.check == name) return c;
  throw std::runtime_error("no check " + name);
}

TEST(GuideCheck, CamFollowersByHand) {
  const testing::SizingCase f = carriage();
  GuideRating r;
  r.id = "CF 20";
  r.C = 20700, r.C0 = 34600, r.outer_diameter = 0.052, r.fr_max = 34600, r.track_capacity = 5190;
  r.load_factor = 1.2;
  const std::vector<ComponentVerdict> vs = check_guide(f.model, 0, r, f.envelope, f.plan, f.history);
  ASSERT_EQ(vs.size(), 4u);
  const double P = 100 * 9.81 / 4;  // 245.25 N on each roller
  // the cycle: 2 m out and 2 m back, trapezoids of 0.5 s ramps and 0.5 s cruise, two 0.5 s dwells
  ASSERT_NEAR(f.plan.duration, 2 * (2000.0 / 2000 + 2.0 / 4) + 1.0, 1e-9);
  const double hours_per_metre = f.plan.duration / 4.0 / 3600;
  for (const ComponentVerdict& v : vs) {
    EXPECT_EQ(v.kind, ComponentKind::guide);
    EXPECT_NEAR(check(v, "peak_load_N").value, P, 1e-9) << v.id;
    EXPECT_NEAR(check(v, "static_safety").value, 34600 / P, 1e-9) << v.id;
    EXPECT_NEAR(check(v, "track_load_N").margin, 5190 / P - 1, 1e-9) << v.id;
    EXPECT_NEAR(check(v, "equivalent_load_N").value, 1.2 * P, 1e-6) << v.id;
    const double life_m = std::pow(20700 / (1.2 * P), 10.0 / 3) * 1e6 * std::numbers::pi * 0.052;
    EXPECT_NEAR(check(v, "life_km").value / (life_m / 1e3), 1, 1e-9) << v.id;
    EXPECT_NEAR(check(v, "life_h").value / (life_m * hours_per_metre), 1, 1e-9) << v.id;
    EXPECT_TRUE(v.pass()) << v.id;
  }
}

TEST(GuideCheck, TooSmallARollerFailsItsNamedChecks) {
  const testing::SizingCase f = carriage();
  GuideRating r;
  r.id = "tiny";
  r.C = 300, r.C0 = 400, r.outer_diameter = 0.01;
  const std::vector<ComponentVerdict> vs = check_guide(f.model, 0, r, f.envelope, f.plan, f.history);
  for (const ComponentVerdict& v : vs) {
    EXPECT_FALSE(v.pass());
    EXPECT_FALSE(check(v, "static_safety").pass);  // 400 / 245 = 1.6 < 2
    EXPECT_TRUE(check(v, "peak_load_N").pass);     // but under C0
    EXPECT_FALSE(check(v, "life_h").pass);
    EXPECT_LT(check(v, "life_h").margin, 0);
  }
}

TEST(GuideCheck, BallCarriagesOnTheirRatingBasis) {
  const testing::SizingCase f = carriage();
  GuideRating r;
  r.carriage = true;
  r.element = RollingElement::ball;
  r.C = 18000, r.C0 = 28000, r.rating_distance = 50e3;
  const std::vector<ComponentVerdict> vs = check_guide(f.model, 0, r, f.envelope, f.plan, f.history);
  const double P = 100 * 9.81 / 4;  // radial; the lateral (axial) load is 0 here
  for (const ComponentVerdict& v : vs)
    EXPECT_NEAR(check(v, "life_km").value, std::pow(18000 / P, 3) * 50, 1e-6 * std::pow(18000 / P, 3) * 50);
}

// The same carriage with its mass 1 m above the rollers: at the full 4 m/s^2 the pitch moment
// m a h = 100 * 4 * 1 = 400 N*m exceeds the 100 * 9.81 * 0.3 = 294 N*m that gravity on the
// front rollers can hold (the rollers push only), so the carriage tips onto its front pair from
// a = 9.81 * 0.3 / 1 = 2.94 m/s^2 on; at rest it stands.
testing::SizingCase top_heavy_carriage() {
  std::string text = std::string(testing::kSlideAxis) + roller("T1", "300", "100") + roller("T2", "-300", "100") +
                     roller("T3", "-300", "-100") + roller("T4", "300", "-100") + testing::kSlideBodyAndCycle;
  const std::string at = "com = [\"0 mm\", \"0 mm\", \"0 mm\"]";
  text.replace(text.find(at), at.size(), "com = [\"0 mm\", \"0 mm\", \"1000 mm\"]");
  return testing::SizingCase(text);
}

TEST(GuideCheck, ALayoutThatTipsFailsWithTheConfigurationWhereItTips) {
  const testing::SizingCase f = top_heavy_carriage();
  GuideRating r;
  r.id = "CF 20";
  r.C = 20700, r.C0 = 34600, r.outer_diameter = 0.052;
  const std::vector<ComponentVerdict> vs = check_guide(f.model, 0, r, f.envelope, f.plan, f.history);
  ASSERT_FALSE(vs.empty());
  const ComponentVerdict& layout = vs.front();
  EXPECT_EQ(layout.kind, ComponentKind::guide);
  EXPECT_EQ(layout.id, "layout");
  EXPECT_FALSE(layout.pass());
  // the envelope's case: an acceleration beyond the 2.94 m/s^2 at which the carriage tips
  const ComponentCheck& env = check(layout, "holds_load");
  ASSERT_TRUE(env.governing.has_value());
  EXPECT_GT(std::abs(env.governing->a[0]), 9.81 * 0.3 / 1.0);
  EXPECT_LT(env.margin, 0);
  // the cycle's: its first ramp at 4 m/s^2 tips it at once
  const ComponentCheck& cyc = check(layout, "holds_load_in_cycle");
  ASSERT_TRUE(cyc.governing.has_value());
  EXPECT_GT(std::abs(cyc.governing->a[0]), 9.81 * 0.3 / 1.0);
  // the same carriage with its mass at the rollers' height holds everywhere: no layout verdict
  const testing::SizingCase low = carriage();
  for (const ComponentVerdict& v : check_guide(low.model, 0, r, low.envelope, low.plan, low.history))
    EXPECT_NE(v.id, "layout");
}

}  // namespace
}  // namespace gantry
