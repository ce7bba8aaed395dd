// finalize_model: what it derives from the bodies (each link's lumped body, with and without the
// payload, by the parallel-axis theorem) and from the rollers (a layout that cannot carry a
// component of its guide load is refused, naming it).
#include "gantry/model/finalize.hpp"

#include <gtest/gtest.h>

#include "gantry/core/error.hpp"

namespace gantry {
namespace {

Model one_axis_two_bodies() {
  Model m;
  Axis z;
  z.name = "Z";
  z.direction = Vector3::UnitZ();
  z.v_max = 1, z.a_max = 1, z.d_max = 1;
  m.axes.push_back(z);
  Body slide;
  slide.name = "slide";
  slide.mass = 3;
  slide.com = {0, 0, 0};
  Body tool = slide;
  tool.name = "tool";
  tool.mass = 1;
  tool.com = {0.4, 0, 0};
  tool.payload = true;
  m.bodies = {slide, tool};
  return m;
}

TEST(Finalize, LumpsEachLinksBodiesWithAndWithoutThePayload) {
  Model m = one_axis_two_bodies();
  finalize_model(m);
  const Axis& z = m.axes[0];
  EXPECT_EQ(z.carried.mass, 3);
  EXPECT_EQ(z.carried_all.mass, 4);
  EXPECT_NEAR((z.carried_all.com - Vector3(0.1, 0, 0)).norm(), 0, 1e-15);
  // point masses 3 kg at x = 0 and 1 kg at x = 0.4 about their centre at 0.1: 3 * 0.01 + 1 * 0.09
  EXPECT_NEAR(z.carried_all.inertia(1, 1), 0.12, 1e-15);
  EXPECT_NEAR(z.carried_all.inertia(2, 2), 0.12, 1e-15);
  EXPECT_NEAR(z.carried_all.inertia(0, 0), 0, 1e-15);
}

TEST(Finalize, RefusesRollersThatCannotCarryAComponent) {
  Model m = one_axis_two_bodies();
  // two rollers on one line along Y, pressing along X: nothing holds a force along Y
  for (const double z : {-0.1, 0.1}) {
    Roller r;
    r.name = "R" + std::to_string(m.axes[0].rollers.size());
    r.p_OR = {0, 0, z};
    r.radial = Vector3::UnitX();
    r.bilateral = true;
    m.axes[0].rollers.push_back(r);
  }
  EXPECT_THROW(finalize_model(m), InputError);
}

}  // namespace
}  // namespace gantry
