// tests/data/urdf/fp4.urdf (the FP 4 reference written as a URDF, its frames turned) imported and
// completed from data/fp4.toml gives the reference's loads; tests/data/urdf/portal_gantry.urdf
// gives the joint forces MuJoCo computes on the same URDF; what cannot be mapped is noted; bad
// URDFs are errors at their element.
#include "gantry/exchange/urdf.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "gantry/io/scenario.hpp"
#include "gantry/io/text_file.hpp"
#include "gantry/loads/data.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/model/finalize.hpp"
#include "gantry/model/state.hpp"
#include "support/mujoco.hpp"
#include "support/random_model.hpp"

namespace gantry {
namespace {

namespace fs = std::filesystem;
const fs::path kUrdfDir = fs::path(GANTRY_SOURCE_DIR) / "tests" / "data" / "urdf";

std::string urdf_text(const char* name) { return read_text_file((kUrdfDir / name).string(), "URDF", kMaxUrdfBytes); }

// random states within the ranges (test_support::random_state)
std::vector<State> random_states(const Model& m, unsigned seed, int count) {
  test_support::Random r(seed);
  std::vector<State> states;
  for (int i = 0; i < count; ++i) states.push_back(test_support::random_state(m, r));
  return states;
}

// the largest difference of the two evaluations' centre loads, drives and roller loads, relative
// to the largest load (forces, moments over 1 m)
double loads_difference(const Model& a, const Model& b, const State& s) {
  Data da(a), db(b);
  evaluate_loads(a, s, da);
  evaluate_loads(b, s, db);
  double scale = 1e-12, diff = 0;
  for (int k = 0; k < a.n_axes(); ++k) {
    const AxisLoads& x = da.axis[k];
    const AxisLoads& y = db.axis[k];
    scale = std::max({scale, x.centre_load_W.force.norm(), x.centre_load_W.moment.norm()});
    diff = std::max({diff, (x.centre_load_W.force - y.centre_load_W.force).norm(),
                     (x.centre_load_W.moment - y.centre_load_W.moment).norm(), std::abs(x.drive - y.drive),
                     std::abs(x.friction_N - y.friction_N)});
    for (size_t i = 0; i < x.rollers.size(); ++i)
      diff = std::max({diff, std::abs(x.rollers[i].radial_N - y.rollers[i].radial_N),
                       std::abs(x.rollers[i].axial_N - y.rollers[i].axial_N)});
  }
  return diff / scale;
}

// ---- the FP 4 as a URDF ----

TEST(UrdfImport, Fp4MapsItsJointsAndLinks) {
  const UrdfImport u = import_urdf(urdf_text("fp4.urdf"), "fp4.urdf");
  EXPECT_EQ(u.robot_name, "FP 4 reference");
  EXPECT_EQ(u.root_link, "base");
  EXPECT_TRUE(u.notes.empty());
  ASSERT_EQ(u.axes.size(), 4u);
  const Model ref = load_reference();
  for (int k = 0; k < 4; ++k) {
    const Axis& a = u.axes[k].axis;
    const Axis& r = ref.axes[k];
    SCOPED_TRACE(a.name);
    EXPECT_EQ(a.name, r.name);
    EXPECT_EQ(a.kind, r.kind);
    EXPECT_LT((a.direction - r.direction).norm(), 1e-15);
    EXPECT_NEAR(a.range_min, r.range_min, 1e-12);
    EXPECT_NEAR(a.range_max, r.range_max, 1e-12);
    EXPECT_NEAR(a.v_max, r.v_max, 1e-12);
    EXPECT_TRUE(u.axes[k].has_velocity);
  }
  EXPECT_LT((u.axes[3].axis.origin - ref.axes[3].origin).norm(), 1e-15);
  EXPECT_NEAR(u.axes[0].effort, 8000, 0);
  // each link is the reference's body of that name, undone from its turned frames
  ASSERT_EQ(u.bodies.size(), ref.bodies.size());
  for (const ImportedBody& ib : u.bodies) {
    const Body& b = ib.body;
    SCOPED_TRACE(b.name);
    const int r = ref.body_index(b.name);
    ASSERT_GE(r, 0);
    EXPECT_EQ(b.axis, ref.bodies[r].axis);
    EXPECT_DOUBLE_EQ(b.mass, ref.bodies[r].mass);
    EXPECT_LT((b.com - ref.bodies[r].com).norm(), 1e-12);
    EXPECT_LT((b.inertia - ref.bodies[r].inertia).norm(), 1e-12);
  }
  EXPECT_EQ(u.bodies[3].body.name, "orientation");
  EXPECT_EQ(u.bodies[3].joint, "orientation_mount");
  EXPECT_EQ(u.bodies[2].joint, "");
}

// the scenario written, with what URDF does not carry taken from data/fp4.toml (the rollers,
// drives, centres, accelerations, friction and the payload), gives the reference's loads
TEST(UrdfImport, Fp4ScenarioCompletedFromTheReferenceGivesItsLoads) {
  const UrdfImport u = import_urdf(urdf_text("fp4.urdf"), "fp4.urdf");
  const std::string text = urdf_scenario_toml(u);
  Diagnostics diag;
  Model m = compile_scenario(text, "fp4_imported.toml", diag);
  EXPECT_TRUE(diag.warnings.empty());
  const Model ref = load_reference();
  ASSERT_EQ(m.n_axes(), ref.n_axes());
  for (int k = 0; k < m.n_axes(); ++k) {
    Axis& a = m.axes[k];
    const Axis& r = ref.axes[k];
    EXPECT_DOUBLE_EQ(a.a_max, a.v_max / kPlaceholderTacc);
    a.a_max = r.a_max;
    a.d_max = r.d_max;
    a.centre_name = r.centre_name;
    a.centre_at = r.centre_at;
    a.centre_moves = r.centre_moves;
    a.rollers = r.rollers;
    a.drive = r.drive;
  }
  for (Body& b : m.bodies) b.payload = ref.bodies[ref.body_index(b.name)].payload;
  m.friction = ref.friction;
  finalize_model(m);
  double worst = 0;
  for (const State& s : random_states(ref, 17u, 200)) worst = std::max(worst, loads_difference(ref, m, s));
  EXPECT_LT(worst, 1e-9);
  State plus = State::rest(ref);
  for (int k = 0; k < ref.n_axes(); ++k) plus.a[k] = ref.axes[k].a_max;
  EXPECT_LT(loads_difference(ref, m, plus), 1e-9);
}

// the written scenario states what it assumed, and loads as it is
TEST(UrdfImport, ScenarioMarksItsPlaceholders) {
  const UrdfImport u = import_urdf(urdf_text("fp4.urdf"), "fp4.urdf");
  const std::string text = urdf_scenario_toml(u);
  EXPECT_NE(text.find("name = \"X\"                              # URDF joint 'X' (prismatic), line 11\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("t_acc = \"0.5 s\"                         # fill in"), std::string::npos);
  EXPECT_NE(text.find("centre_at = [\"0 mm\", \"0 mm\", \"250 mm\"]  # fill in: the calculus centre"),
            std::string::npos);
  EXPECT_NE(text.find("# [[axis.roller]]\n"), std::string::npos);
  EXPECT_NE(text.find("# the URDF's effort limit: 8000 N"), std::string::npos);
  EXPECT_NE(text.find("name = \"orientation\"                    # URDF link 'orientation', line 70, fixed by "
                      "joint 'orientation_mount'"),
            std::string::npos);
  const Model written = compile_scenario(text, "fp4_imported.toml");
  const Model direct = model_of(u);
  for (const State& s : random_states(direct, 5u, 20)) EXPECT_LT(loads_difference(direct, written, s), 1e-9);
}

// ---- a portal gantry: MuJoCo reads the same URDF ----

TEST(UrdfImport, PortalGantryGivesMuJoCosJointForces) {
  std::string text = urdf_text("portal_gantry.urdf");
  const UrdfImport u = import_urdf(text, "portal_gantry.urdf");
  ASSERT_EQ(u.axes.size(), 3u);
  // by hand: the base is turned 90 deg about y (its z is the world's x); the trolley's frame is the
  // base's turned by roll and pitch -90 deg, which is a turn of -90 deg about the world's x
  EXPECT_LT((u.axes[0].axis.direction - Vector3(-1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((u.axes[1].axis.direction - Vector3(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((u.axes[2].axis.direction - Vector3(0, 0, 1)).norm(), 1e-15);
  ASSERT_EQ(u.bodies.size(), 4u);  // the base rests on the floor
  ASSERT_EQ(u.notes.size(), 1u);
  EXPECT_EQ(u.notes[0],
            "portal_gantry.urdf:19:3: note: link 'base' rests on the base (no moving joint between it and the root): "
            "its 400 kg load no axis and are left out");
  EXPECT_EQ(u.bodies[3].body.name, "tool");
  EXPECT_EQ(u.bodies[3].body.axis, 2);

  const Model model = model_of(u);
  // MuJoCo's own URDF reader, every link kept as a body
  text.insert(text.find("  <link name=\"root\"/>"),
              "  <mujoco><compiler fusestatic=\"false\" discardvisual=\"true\"/></mujoco>\n");
  test_support::MjModelPtr m = test_support::load_mujoco(text, "portal_gantry.urdf");
  ASSERT_TRUE(m);
  ASSERT_EQ(m->nv, 3);
  std::vector<State> states = random_states(model, 99u, 50);
  for (State& s : states) s.payload = true;
  const double worst = test_support::worst_drive_error(model, m.get(), states);
  RecordProperty("max_rel_error", std::to_string(worst));

  // its scenario, read back, keeps the full tensors
  const Model written = compile_scenario(urdf_scenario_toml(u), "portal.toml");
  for (const State& s : random_states(model, 3u, 20)) EXPECT_LT(loads_difference(model, written, s), 1e-8);
}

// ---- what cannot be mapped ----

constexpr const char* kInertia = R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>)";

std::string link(const std::string& name, double mass) {
  return "  <link name=\"" + name + "\"><inertial><mass value=\"" + std::to_string(mass) + "\"/>" + kInertia +
         "</inertial></link>\n";
}

TEST(UrdfImport, NotesWhatItCannotMap) {
  const std::string xml =
      "<robot name=\"r\">\n"
      "  <link name=\"base\"/>\n"
      "  <joint name=\"x\" type=\"prismatic\"><parent link=\"base\"/><child link=\"slide\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n" +
      link("slide", 10) +
      "  <joint name=\"spindle\" type=\"continuous\"><parent link=\"slide\"/><child link=\"tool\"/>"
      "<origin xyz=\"0 0 -0.5\"/><axis xyz=\"0 0 1\"/><limit effort=\"1\" velocity=\"10\"/></joint>\n" +
      link("tool", 2) +
      "  <joint name=\"finger\" type=\"prismatic\"><parent link=\"tool\"/><child link=\"finger\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"0.1\" effort=\"1\" velocity=\"0.1\"/>"
      "<mimic joint=\"x\"/></joint>\n" +
      link("finger", 1) +
      "  <joint name=\"brace\" type=\"fixed\"><parent link=\"base\"/><child link=\"finger\"/></joint>\n"
      "  <joint name=\"float\" type=\"floating\"><parent link=\"slide\"/><child link=\"free\"/></joint>\n" +
      link("free", 1) + "</robot>\n";
  const UrdfImport u = import_urdf(xml, "r.urdf");
  ASSERT_EQ(u.axes.size(), 1u);
  ASSERT_EQ(u.bodies.size(), 4u);
  for (const ImportedBody& b : u.bodies) EXPECT_EQ(b.body.axis, 0) << b.body.name;
  EXPECT_LT((u.bodies[1].body.com - Vector3(0, 0, -0.5)).norm(), 1e-15);
  ASSERT_EQ(u.notes.size(), 4u);
  EXPECT_EQ(u.notes[0],
            "r.urdf:9:3: note: joint 'brace' closes a chain (link 'finger' is already the child of joint 'finger'): "
            "left out, a closed chain's loads need its own analysis");
  EXPECT_EQ(u.notes[1],
            "r.urdf:5:3: note: joint 'spindle' is continuous: not an axis (an axis needs a range); its links are "
            "taken as fixed where the joint is at 0");
  EXPECT_EQ(u.notes[2],
            "r.urdf:7:3: note: joint 'finger' is a mimic joint (it follows joint 'x'): not an axis of its own; its "
            "links are taken as fixed where the joint is at 0");
  EXPECT_EQ(u.notes[3],
            "r.urdf:10:3: note: joint 'float' is floating: not an axis (a gantry's axes each move along or about one "
            "direction); its links are taken as fixed where the joint is at 0");
  // the scenario lists them and loads
  const std::string text = urdf_scenario_toml(u);
  EXPECT_NE(text.find("# Not mapped:\n#   r.urdf:9:3: note: joint 'brace' closes a chain"), std::string::npos);
  EXPECT_EQ(compile_scenario(text, "r.toml").bodies.size(), 4u);
}

TEST(UrdfImport, MissingVelocityLimitIsAPlaceholder) {
  const std::string xml =
      "<robot name=\"r\">\n  <link name=\"base\"/>\n"
      "  <joint name=\"z\" type=\"prismatic\"><parent link=\"base\"/><child link=\"ram\"/><axis xyz=\"0 0 1\"/>\n"
      "    <limit lower=\"-1\" upper=\"0\" effort=\"0\" velocity=\"0\"/></joint>\n" +
      link("ram", 5) + "</robot>\n";
  const UrdfImport u = import_urdf(xml, "r.urdf");
  ASSERT_EQ(u.notes.size(), 1u);
  EXPECT_EQ(u.notes[0], "r.urdf:4:5: note: joint 'z' gives no velocity limit: v_max is a placeholder");
  EXPECT_FALSE(u.axes[0].has_velocity);
  const std::string text = urdf_scenario_toml(u);
  EXPECT_NE(text.find("v_max = \"1 m/s\"                         # fill in: the URDF gives no velocity limit"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("effort limit"), std::string::npos);
}

// ---- invalid URDFs: errors at their element ----

std::string error_of(const std::string& xml) {
  try {
    import_urdf(xml, "bad.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string robot(const std::string& body) {
  return "<robot name=\"r\">\n  <link name=\"base\"/>\n" + body + "</robot>\n";
}

std::string slide(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"prismatic\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/>" + extra + "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
}

TEST(UrdfImport, InvalidInputsAreErrorsAtTheirElement) {
  struct Bad {
    std::string xml, message;
  };
  const std::vector<Bad> cases = {
      {"<robot name=\"r\">\n  <link name=\"base\">\n</robot>\n",
       "bad.urdf:3:1: error: XML: Error reading end tag, expected a well-formed URDF"},
      {"<model name=\"r\"/>\n", "bad.urdf:1:1: error: root element <model>, expected <robot>"},
      {robot("  <xacro:property name=\"l\" value=\"1\"/>\n"),
       "bad.urdf:3:3: error: <xacro:property> is xacro, expected plain URDF (expand it with xacro first)"},
      {robot("  <joint name=\"x\" type=\"prismatic\"><parent link=\"base\"/><child link=\"s\"/>"
             "<limit lower=\"0\" upper=\"1\"/></joint>\n" +
             link("s", 1)),
       "bad.urdf:3:3: error: urdfdom: joint limit: no effort; Could not parse limit element for joint [x]; joint xml "
       "is not initialized correctly, expected a URDF that urdfdom reads"},
      {robot("  <link name=\"base\"/>\n"),
       "bad.urdf:3:3: error: urdfdom: link 'base' is not unique, expected a URDF that urdfdom reads"},
      {robot(slide("x", "base", "s") + "  <link name=\"s\"><inertial><mass value=\"-2\"/>" + kInertia +
             "</inertial></link>\n"),
       "bad.urdf:4:28: error: link 's': mass -2 kg, expected a mass >= 0"},
      {robot(slide("x", "base", "s") +
             "  <link name=\"s\"><inertial><mass value=\"2\"/>"
             "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"3\"/></inertial></link>\n"),
       "bad.urdf:4:45: error: link 's': no body has this inertia (principal moments 1, 1, 3 kg*m^2), expected "
       "principal moments >= 0, each at most the sum of the other two"},
      {robot(slide("x", "base", "s", "<axis xyz=\"0 0 0\"/>") + link("s", 1)),
       "bad.urdf:3:74: error: joint 'x': axis 0 0 0, expected a nonzero direction"},
      {robot("  <joint name=\"x\" type=\"prismatic\"><parent link=\"base\"/><child link=\"s\"/>"
             "<limit lower=\"1\" upper=\"0\" effort=\"1\" velocity=\"1\"/></joint>\n" +
             link("s", 1)),
       "bad.urdf:3:74: error: joint 'x': lower limit 1 above upper limit 0, expected lower <= upper"},
      {robot(slide("x", "base", "s") + link("s", 1) + slide("x2", "base", "t") + link("t", 1)),
       "bad.urdf:5:3: error: joints 'x' and 'x2' both move on the base, expected one serial chain of axes (each "
       "moving joint on the link of the one before it)"},
      {robot(slide("a1", "base", "l1") + link("l1", 1) + slide("a2", "l1", "l2") + link("l2", 1) +
             slide("a3", "l2", "l3") + link("l3", 1) + slide("a4", "l3", "l4") + link("l4", 1) +
             slide("a5", "l4", "l5") + link("l5", 1) + slide("a6", "l5", "l6") + link("l6", 1) +
             slide("a7", "l6", "l7") + link("l7", 1)),
       "bad.urdf:15:3: error: joint 'a7' would be axis 7, expected at most 6 axes"},
      {robot("  <joint name=\"f\" type=\"fixed\"><parent link=\"base\"/><child link=\"s\"/></joint>\n" + link("s", 1)),
       "bad.urdf:1:1: error: no prismatic or revolute joint that could be mapped, expected at least one to become an "
       "axis"},
  };
  for (const Bad& c : cases) EXPECT_EQ(error_of(c.xml), c.message) << c.xml;
}

TEST(UrdfImport, FileErrorsNameTheFile) {
  const std::string missing = (kUrdfDir / "none.urdf").string();
  try {
    import_urdf_file(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": error: cannot open the file, expected a readable URDF file");
  }
}

}  // namespace
}  // namespace gantry
