// The MJCF of a model, loaded by MuJoCo (mj_loadXML), gives our drive forces as mj_inverse's joint
// forces: the FP 4 reference with and without its payload, random chains (turned inertias, rotary
// axes anywhere), an axis that carries nothing; and it says what it leaves out.
#include "gantry/exchange/mjcf.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "gantry/io/scenario.hpp"
#include "gantry/model/finalize.hpp"
#include "support/mujoco.hpp"
#include "support/random_model.hpp"

namespace gantry {
namespace {

using test_support::load_mujoco;
using test_support::worst_drive_error;

std::vector<State> states_of(const Model& m, unsigned seed, int count, bool payload) {
  test_support::Random r(seed);
  std::vector<State> states;
  for (int i = 0; i < count; ++i) {
    states.push_back(test_support::random_state(m, r));
    states.back().payload = payload;
  }
  return states;
}

TEST(Mjcf, Fp4GivesOurDriveForces) {
  const Model model = load_reference();
  const MjcfExport out = model_mjcf(model);
  test_support::MjModelPtr m = load_mujoco(out.xml);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nv, 4);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "object"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "X"), 0);
  EXPECT_EQ(m->nu, 4);
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_NEAR(mass, 985, 1e-9);  // every body, the payload in
  EXPECT_NEAR(m->jnt_range[2 * mj_name2id(m.get(), mjOBJ_JOINT, "Y") + 0], -3.2, 1e-15);
  EXPECT_LT(worst_drive_error(model, m.get(), states_of(model, 4u, 200, true)), 1e-9);
  // only the guides' friction is left out
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_EQ(out.notes[0],
            "the guides' friction (0.01) is not in the MJCF: its drive forces are without it, as gantry's drive forces "
            "are (friction_N apart)");
}

TEST(Mjcf, WithoutThePayload) {
  const Model model = load_reference();
  test_support::MjModelPtr m = load_mujoco(model_mjcf(model, /*payload=*/false).xml);
  ASSERT_TRUE(m);
  EXPECT_LT(mj_name2id(m.get(), mjOBJ_BODY, "object"), 0);
  EXPECT_LT(worst_drive_error(model, m.get(), states_of(model, 5u, 100, false)), 1e-9);
}

TEST(Mjcf, RandomChainsGiveOurDriveForces) {
  test_support::Random r(2024u);
  for (int i = 0; i < 40; ++i) {
    Model model = test_support::random_model(r);
    model.loads.clear();  // [[force]] loads are MuJoCo's xfrc_applied at run time, not the file's
    for (Body& b : model.bodies) b.payload = false;
    finalize_model(model);
    const MjcfExport out = model_mjcf(model);
    test_support::MjModelPtr m = load_mujoco(out.xml);
    ASSERT_TRUE(m) << "chain " << i;
    EXPECT_EQ(m->nv, model.n_axes());
    EXPECT_LT(worst_drive_error(model, m.get(), states_of(model, 100u + i, 20, true)), 1e-9) << "chain " << i;
  }
}

// an axis that carries nothing gets a negligible mass, which MuJoCo needs, and a note
TEST(Mjcf, EmptyAxisGetsANegligibleMass) {
  const std::string text = R"(
name = "two & \"axes\""
[[axis]]
name = "X"
direction = [1, 0, 0]
range = ["0 mm", "1000 mm"]
v_max = "1 m/s"
a_max = "2 m/s^2"
[[axis]]
name = "Z"
direction = [0, 0, 1]
range = ["-500 mm", "0 mm"]
v_max = "1 m/s"
a_max = "3 m/s^2"
[[body]]
name = "Z"
axis = "Z"
mass = "20 kg"
com = ["100 mm", "0 mm", "-300 mm"]
inertia = ["0.2 kg*m^2", "0.3 kg*m^2", "0.4 kg*m^2"]
inertia_products = ["0.01 kg*m^2", "0 kg*m^2", "-0.02 kg*m^2"]
[[force]]
body = "Z"
force = ["0 N", "0 N", "-10 N"]
)";
  const Model model = compile_scenario(text, "two.toml");
  const MjcfExport out = model_mjcf(model);
  ASSERT_EQ(out.notes.size(), 2u);
  EXPECT_EQ(out.notes[0],
            "axis 'X' carries no body: MuJoCo needs a mass on each moving body, it gets 1e-09 kg at its centre");
  EXPECT_EQ(out.notes[1],
            "the scenario's 1 [[force]] load is not in the MJCF (MuJoCo applies such forces at run time, "
            "xfrc_applied)");
  test_support::MjModelPtr m = load_mujoco(out.xml);
  ASSERT_TRUE(m);
  // the body named like its axis keeps its name, the axis' body is renamed
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "Z_link"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "Z"), 0);
  Model without_force = model;
  without_force.loads.clear();
  finalize_model(without_force);
  // the negligible mass: 1e-9 kg at 3 m/s^2 against forces of some 100 N
  EXPECT_LT(worst_drive_error(without_force, m.get(), states_of(model, 6u, 50, true)), 1e-9);
}

}  // namespace
}  // namespace gantry
