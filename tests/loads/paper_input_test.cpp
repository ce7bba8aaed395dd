// The paper method's inputs read off a model, and the two input forms giving identical results.
#include "gantry/loads/paper_input.hpp"

#include <gtest/gtest.h>

#include "gantry/io/scenario.hpp"
#include "gantry/io/writer.hpp"
#include "gantry/loads/evaluate.hpp"

namespace gantry {
namespace {

State paper_case(const Model& m) {
  State s = State::rest(m);
  for (int k = 0; k < m.n_axes(); ++k) s.a[k] = m.axes[k].a_max;
  return s;
}

TEST(PaperInput, LettersOfTheReferenceComeBack) {
  const Model m = load_reference();
  const PaperSetup p = paper_setup(m, paper_case(m));
  const PaperScheme& s = p.input.letters;
  const PaperScheme& given = *m.scheme;
  const double* got[] = {&s.a, &s.b, &s.c, &s.d, &s.e, &s.f, &s.h, &s.i, &s.j, &s.k,
                         &s.l, &s.r, &s.n, &s.o, &s.p, &s.u, &s.v, &s.s, &s.w};
  const double* want[] = {&given.a, &given.b, &given.c, &given.d, &given.e, &given.f, &given.h,
                          &given.i, &given.j, &given.k, &given.l, &given.r, &given.n, &given.o,
                          &given.p, &given.u, &given.v, &given.s, &given.w};
  for (size_t i = 0; i < std::size(got); ++i) EXPECT_NEAR(*got[i], *want[i], 1e-12) << i;
  EXPECT_DOUBLE_EQ(p.input.m[2], 25);                     // the flange belongs to the orientation system
  EXPECT_NEAR(p.input.J_flange, 5 * 0.08 * 0.08, 1e-15);  // the paper's ring m R^2
  EXPECT_NEAR(p.input.J_object, 0.4, 1e-12);
  EXPECT_NEAR(p.input.J_effector, 0.45 + 2 * (0.003 + 5 * 0.0144), 1e-12);
  EXPECT_NEAR(p.input.eps4, 2 * M_PI / 0.3, 1e-12);
}

TEST(PaperInput, TheColumnTravelChangesTheDepths) {
  const Model m = load_reference();
  State s = paper_case(m);
  s.q[2] = 0.5;  // Z up 500 mm: every column body 500 mm closer to O1
  const PaperSetup p = paper_setup(m, s);
  EXPECT_NEAR(p.input.letters.a, 1.45, 1e-12);
  EXPECT_NEAR(p.input.letters.d, 0.1, 1e-12);
}

TEST(PaperInput, BothInputFormsGiveIdenticalResults) {
  const Model scheme = load_reference();
  const Model general = compile_scenario(general_form_toml(scheme), "general.toml");
  ASSERT_FALSE(general.scheme.has_value());
  State s = paper_case(scheme);
  s.q = {1.0, -0.7, 0.4, 0.3};
  s.v[3] = 2;
  Data a(scheme), b(general);
  evaluate_loads(scheme, s, a);
  evaluate_loads(general, s, b);
  for (int k = 0; k < scheme.n_axes(); ++k) {
    EXPECT_EQ(a.axis[k].centre_load_W.force, b.axis[k].centre_load_W.force);
    EXPECT_EQ(a.axis[k].centre_load_W.moment, b.axis[k].centre_load_W.moment);
    EXPECT_EQ(a.axis[k].drive, b.axis[k].drive);
    for (size_t i = 0; i < a.axis[k].rollers.size(); ++i) {
      EXPECT_EQ(a.axis[k].rollers[i].radial_N, b.axis[k].rollers[i].radial_N);
      EXPECT_EQ(a.axis[k].rollers[i].axial_N, b.axis[k].rollers[i].axial_N);
    }
  }
  const PaperResult pa = paper_loads(paper_setup(scheme, s).input);
  const PaperResult pb = paper_loads(paper_setup(general, s).input);
  EXPECT_EQ(pa.O1.moment, pb.O1.moment);
  EXPECT_EQ(pa.O3.moment, pb.O3.moment);
  EXPECT_EQ(pa.Mz4, pb.Mz4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(pa.axis2[i].radial, pb.axis2[i].radial);
}

TEST(PaperInput, AModelWithoutRolesIsRefused) {
  Model m = compile_scenario(R"(
[[axis]]
name = "X"
direction = [1, 0, 0]
range = ["0 mm", "100 mm"]
v_max = "1 m/s"
a_max = "1 m/s^2"
[[body]]
name = "b"
axis = "X"
mass = "1 kg"
com = ["0 m", "0 m", "0 m"]
)",
                             "plain.toml");
  try {
    paper_setup(m, State::rest(m));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "plain.toml: error: --method paper: needs a body with role 'object'");
  }
}

}  // namespace
}  // namespace gantry
