#include "gantry/core/types.hpp"

#include <gtest/gtest.h>

#include "gantry/core/error.hpp"

namespace gantry {
namespace {

TEST(Wrench, ShiftedAddsRCrossF) {
  // a 10 N force along -Z at the origin seen from B = (1, 0, 0): M_B = (A - B) x F = (-1,0,0) x (0,0,-10) = (0,-10,0)
  const Wrench w{{0, 0, -10}, {0, 0, 0}};
  const Wrench at_b = shifted(w, {1, 0, 0});
  EXPECT_EQ(at_b.force, w.force);
  EXPECT_DOUBLE_EQ(at_b.moment.x(), 0);
  EXPECT_DOUBLE_EQ(at_b.moment.y(), -10);
  EXPECT_DOUBLE_EQ(at_b.moment.z(), 0);
}

TEST(Wrench, ShiftIsInvertibleAndComposes) {
  const Wrench w{{1.5, -2, 3}, {0.3, 0.2, -0.1}};
  const Vector3 p1(0.4, -1, 2), p2(-3, 0.5, 0.25);
  const Wrench back = shifted(shifted(w, p1), -p1);
  EXPECT_NEAR((back.moment - w.moment).norm(), 0, 1e-15);
  const Wrench twice = shifted(shifted(w, p1), p2);
  const Wrench once = shifted(w, p1 + p2);
  EXPECT_NEAR((twice.moment - once.moment).norm(), 0, 1e-14);
}

TEST(Wrench, OfForceAtPointIsMomentAboutOrigin) {
  const Wrench w = wrench_of_force_at({0, 0, -98.1}, {2, 0, 0});
  EXPECT_DOUBLE_EQ(w.moment.y(), 196.2);  // r x F = (2,0,0) x (0,0,-98.1) = (0, 196.2, 0)
}

TEST(Pose, ComposeAppliesRightFirst) {
  Pose a{Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ()).toRotationMatrix(), {1, 0, 0}};
  Pose b{Matrix3::Identity(), {1, 0, 0}};
  const Vector3 x = compose(a, b) * Vector3::Zero();  // b moves to (1,0,0), a turns it to (0,1,0) and shifts
  EXPECT_NEAR((x - Vector3(1, 1, 0)).norm(), 0, 1e-15);
}

TEST(Error, InputErrorIsCompilerStyle) {
  const InputError e({"fp4.toml", 14, 9}, "body 'carriage': mass must be > 0");
  EXPECT_STREQ(e.what(), "fp4.toml:14:9: error: body 'carriage': mass must be > 0");
  EXPECT_EQ(e.detail(), "body 'carriage': mass must be > 0");
}

TEST(Error, PreconditionNamesConditionAndLocation) {
  try {
    GANTRY_THROW_UNLESS(1 + 1 == 3, "arithmetic");
    FAIL() << "did not throw";
  } catch (const PreconditionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arithmetic"), std::string::npos);
    EXPECT_NE(what.find("1 + 1 == 3"), std::string::npos);
    EXPECT_NE(what.find("types_test.cpp"), std::string::npos);
  }
}

}  // namespace
}  // namespace gantry
