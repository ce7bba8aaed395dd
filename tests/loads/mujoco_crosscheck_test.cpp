// Cross-check of the load engine against MuJoCo's inverse dynamics (libmujoco 2.2.2).
//
// Every chain is built twice: as a gantry::Model and as an MJCF model in which
//   - each axis k is a MuJoCo body "L<k>" nested in the previous one, with pos 0 and identity
//     orientation relative to its parent (so its frame coincides with the world at q = 0) and
//     one joint (slide or hinge) with pos = origin and axis = direction;
//   - the first of our bodies on axis k is the inertial of "L<k>", the others are jointless
//     (welded) children "B<k>_<i>" of "L<k>";
//   - inertias are given by principal moments (diaginertia) and the principal-axes quaternion,
//     our 3x3 inertia is R*diag*R^T with R from the same quaternion.
// Compared, per axis k:
//   (1) data.axis[k].drive            vs  qfrc_inverse of joint k;
//   (2) data.axis[k].centre_load_W    vs  -cfrc_int of body L<k>, shifted from
//       subtree_com[body_rootid] to our calculus centre;
//   and, as by-products, p_WO (from MuJoCo's xpos/xmat of the carrier link) and every mass
//   centre (xipos).
// MuJoCo's cfrc_int is the 6D force [torque; force] (world axes, torque about
// subtree_com[body_rootid[b]]) that the parent exerts on the subtree of b, including gravity
// (cacc of the world is -gravity); our centre load is what the subtree exerts on the support,
// hence the minus sign. Pinned by the hand cases below.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gantry/loads/data.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/model/finalize.hpp"
#include "gantry/model/model.hpp"
#include "gantry/model/state.hpp"
#include "support/mujoco.hpp"

namespace gantry {
namespace {

constexpr double kTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;

// what the test knows beyond the gantry model: the principal-axes form of every inertia
struct Principal {
  Eigen::Vector4d quat{1, 0, 0, 0};  // w x y z, unit
  Vector3 diag = Vector3::Zero();
};

struct Case {
  std::string label;
  Model model;
  std::vector<Principal> principal;  // per body
  State state;
};

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
std::string vec(const Vector3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

Matrix3 rotation_of(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// ---------------------------------------------------------------------------------------------
// MJCF

std::string inertial_xml(const Body& b, const Principal& p) {
  return "<inertial pos=\"" + vec(b.com) + "\" quat=\"" + num(p.quat[0]) + " " + num(p.quat[1]) + " " + num(p.quat[2]) +
         " " + num(p.quat[3]) + "\" mass=\"" + num(b.mass) + "\" diaginertia=\"" + vec(p.diag) + "\"/>\n";
}

std::string build_mjcf(const Case& c) {
  const Model& m = c.model;
  std::string xml;
  xml += "<mujoco model=\"crosscheck\">\n";
  xml += "<compiler angle=\"radian\" inertiafromgeom=\"false\" fusestatic=\"false\"/>\n";
  xml += "<option gravity=\"0 0 " + num(-m.gravity) + "\" timestep=\"0.001\">\n";
  xml +=
      "<flag contact=\"disable\" constraint=\"disable\" equality=\"disable\" limit=\"disable\" "
      "frictionloss=\"disable\" passive=\"disable\" actuation=\"disable\"/>\n";
  xml += "</option>\n<worldbody>\n";
  for (int k = 0; k < m.n_axes(); ++k) {
    const Axis& a = m.axes[k];
    xml += "<body name=\"L" + std::to_string(k) + "\" pos=\"0 0 0\" quat=\"1 0 0 0\">\n";
    xml += "<joint name=\"J" + std::to_string(k) + "\" type=\"" + (a.kind == AxisKind::linear ? "slide" : "hinge") +
           "\" pos=\"" + vec(a.origin) + "\" axis=\"" + vec(a.direction) +
           "\" limited=\"false\" damping=\"0\" armature=\"0\" frictionloss=\"0\" stiffness=\"0\"/>\n";
    int count = 0;
    for (size_t b = 0; b < m.bodies.size(); ++b) {
      if (m.bodies[b].axis != k) continue;
      if (count == 0) {
        xml += inertial_xml(m.bodies[b], c.principal[b]);
      } else {
        xml += "<body name=\"B" + std::to_string(b) + "\" pos=\"0 0 0\" quat=\"1 0 0 0\">\n";
        xml += inertial_xml(m.bodies[b], c.principal[b]);
        xml += "</body>\n";
      }
      ++count;
    }
  }
  for (int k = 0; k < m.n_axes(); ++k) xml += "</body>\n";
  xml += "</worldbody>\n</mujoco>\n";
  return xml;
}

using test_support::MjDataPtr;
using test_support::MjModelPtr;

MjModelPtr load_mjcf(const std::string& xml) { return test_support::load_mujoco(xml, "crosscheck.xml"); }

// ---------------------------------------------------------------------------------------------
// comparison

struct Errors {
  double drive = 0, wrench = 0, centre = 0, com = 0;
  double max() const { return std::max({drive, wrench, centre, com}); }
};

struct MjResult {
  std::vector<double> qfrc;         // per axis
  std::vector<Wrench> centre_load;  // -cfrc_int shifted to p_WO (per axis)
  std::vector<Vector3> p_WO;        // from MuJoCo's carrier pose (per axis)
  std::vector<Vector3> com;         // xipos of each of our bodies
};

MjResult run_mujoco(const Case& c) {
  const Model& model = c.model;
  const int n = model.n_axes();
  MjResult r;
  MjModelPtr m = load_mjcf(build_mjcf(c));
  if (!m) return r;
  EXPECT_EQ(m->nv, n);
  EXPECT_EQ(m->nq, n);
  MjDataPtr d(mj_makeData(m.get()));
  std::vector<int> link(n), jnt(n);
  for (int k = 0; k < n; ++k) {
    link[k] = mj_name2id(m.get(), mjOBJ_BODY, ("L" + std::to_string(k)).c_str());
    jnt[k] = mj_name2id(m.get(), mjOBJ_JOINT, ("J" + std::to_string(k)).c_str());
    EXPECT_GE(link[k], 1);
    EXPECT_GE(jnt[k], 0);
    d->qpos[m->jnt_qposadr[jnt[k]]] = c.state.q[k];
    d->qvel[m->jnt_dofadr[jnt[k]]] = c.state.v[k];
    d->qacc[m->jnt_dofadr[jnt[k]]] = c.state.a[k];
  }
  mj_inverse(m.get(), d.get());
  mj_rnePostConstraint(m.get(), d.get());

  auto pose_of = [&](int body) {
    Pose p;
    if (body <= 0) return p;
    for (int i = 0; i < 3; ++i) {
      p.p[i] = d->xpos[3 * body + i];
      for (int j = 0; j < 3; ++j) p.R(i, j) = d->xmat[9 * body + 3 * i + j];
    }
    return p;
  };
  for (int k = 0; k < n; ++k) {
    const Axis& axis = model.axes[k];
    r.qfrc.push_back(d->qfrc_inverse[m->jnt_dofadr[jnt[k]]]);
    const int carrier = axis.carrier_link(k);
    const Vector3 O = pose_of(carrier < 0 ? 0 : link[carrier]) * axis.centre_at;
    r.p_WO.push_back(O);
    const int b = link[k];
    const double* f6 = d->cfrc_int + 6 * b;
    const Vector3 torque(f6[0], f6[1], f6[2]), force(f6[3], f6[4], f6[5]);
    const int root = m->body_rootid[b];
    const Vector3 C(d->subtree_com[3 * root], d->subtree_com[3 * root + 1], d->subtree_com[3 * root + 2]);
    // the parent's force on the subtree, at C; ours is its opposite, moved to O
    const Wrench at_C{-force, -torque};
    r.centre_load.push_back(shifted(at_C, O - C));
  }
  // our body b is the inertial of L<axis> (the first on its axis) or the welded child B<b>
  std::vector<bool> first_seen(n, false);
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const int k = model.bodies[b].axis;
    int id = 0;
    if (!first_seen[k]) {
      id = link[k];
      first_seen[k] = true;
    } else {
      id = mj_name2id(m.get(), mjOBJ_BODY, ("B" + std::to_string(b)).c_str());
    }
    EXPECT_GE(id, 1);
    r.com.emplace_back(d->xipos[3 * id], d->xipos[3 * id + 1], d->xipos[3 * id + 2]);
  }
  return r;
}

double length_scale(const Model& m) {
  double L = 1.0;
  for (const Axis& a : m.axes) L = std::max({L, a.origin.norm(), a.centre_at.norm()});
  for (const Body& b : m.bodies) L = std::max(L, b.com.norm());
  return L;
}

// compares one case; returns the relative errors (and records failures)
Errors crosscheck(const Case& c) {
  const Model& model = c.model;
  Data data(model);
  evaluate_loads(model, c.state, data);
  const MjResult mj = run_mujoco(c);
  Errors e;
  if (mj.qfrc.size() != static_cast<size_t>(model.n_axes())) {
    ADD_FAILURE() << c.label << ": MuJoCo model not built";
    return e;
  }
  const double L = length_scale(model);
  // force scale of the case: the largest centre load, F + M/L, of either engine
  double S = 0;
  for (int k = 0; k < model.n_axes(); ++k) {
    const Wrench& w = data.axis[k].centre_load_W;
    const Wrench& w2 = mj.centre_load[k];
    S = std::max({S, w.force.norm() + w.moment.norm() / L, w2.force.norm() + w2.moment.norm() / L});
  }
  S = std::max(S, 1e-12);
  for (int k = 0; k < model.n_axes(); ++k) {
    const AxisLoads& ours = data.axis[k];
    const bool rotary = model.axes[k].kind == AxisKind::rotary;
    const double drive_err = std::abs(ours.drive - mj.qfrc[k]) / (rotary ? S * L : S);
    const Wrench& w = ours.centre_load_W;
    const Wrench& w2 = mj.centre_load[k];
    const double wrench_err = ((w.force - w2.force).norm() + (w.moment - w2.moment).norm() / L) / S;
    const double centre_err = (ours.p_WO - mj.p_WO[k]).norm() / L;
    e.drive = std::max(e.drive, drive_err);
    e.wrench = std::max(e.wrench, wrench_err);
    e.centre = std::max(e.centre, centre_err);
    EXPECT_LT(drive_err, kTol) << c.label << " axis " << k << (rotary ? " (rotary)" : " (linear)") << ": drive ours "
                               << num(ours.drive) << " vs qfrc_inverse " << num(mj.qfrc[k]);
    EXPECT_LT(wrench_err, kTol) << c.label << " axis " << k << ": centre load ours F=(" << w.force.transpose()
                                << ") M=(" << w.moment.transpose() << ") vs MuJoCo F=(" << w2.force.transpose()
                                << ") M=(" << w2.moment.transpose() << ")";
    EXPECT_LT(centre_err, kTol) << c.label << " axis " << k << ": p_WO ours (" << ours.p_WO.transpose()
                                << ") vs MuJoCo carrier pose (" << mj.p_WO[k].transpose() << ")";
  }
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const double com_err = (body_com_W(model, data, static_cast<int>(b)) - mj.com[b]).norm() / L;
    e.com = std::max(e.com, com_err);
    EXPECT_LT(com_err, kTol) << c.label << " body " << b << ": mass centre ours ("
                             << body_com_W(model, data, static_cast<int>(b)).transpose() << ") vs xipos ("
                             << mj.com[b].transpose() << ")";
  }
  return e;
}

// ---------------------------------------------------------------------------------------------
// random chains

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin() { return integer(0, 1) == 1; }
  Vector3 point(double r) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }
  Vector3 unit() {
    std::normal_distribution<double> n(0, 1);
    Vector3 v;
    do v = Vector3(n(rng_), n(rng_), n(rng_));
    while (v.norm() < 1e-3);
    return v.normalized();
  }
  Eigen::Vector4d quat() {
    std::normal_distribution<double> n(0, 1);
    Eigen::Vector4d q;
    do q = Eigen::Vector4d(n(rng_), n(rng_), n(rng_), n(rng_));
    while (q.norm() < 1e-3);
    return q.normalized();
  }

  // a body with a physically valid inertia (a solid box of random sides, randomly turned)
  void add_body(Case& c, int axis) {
    Body b;
    b.name = "b" + std::to_string(c.model.bodies.size());
    b.axis = axis;
    b.mass = uniform(0.5, 200.0);
    b.com = point(1.5);
    const double x = uniform(0.05, 1.0), y = uniform(0.05, 1.0), z = uniform(0.05, 1.0);
    Principal p;
    p.diag = b.mass / 12.0 * Vector3(y * y + z * z, x * x + z * z, x * x + y * y);
    p.quat = quat();
    const Matrix3 R = rotation_of(p.quat);
    b.inertia = R * p.diag.asDiagonal() * R.transpose();
    c.model.bodies.push_back(b);
    c.principal.push_back(p);
  }

  void add_axis(Case& c, AxisKind kind, const Vector3& direction, const Vector3& origin) {
    Axis a;
    a.name = "A" + std::to_string(c.model.axes.size());
    a.kind = kind;
    a.direction = direction;
    a.origin = origin;
    a.centre_at = point(1.5);
    a.centre_moves = coin();
    c.model.axes.push_back(a);
  }

  void random_state(Case& c, bool moving_last = false) {
    const int n = c.model.n_axes();
    c.state = State::rest(c.model);
    for (int k = 0; k < n; ++k) {
      const bool rotary = c.model.axes[k].kind == AxisKind::rotary;
      c.state.q[k] = rotary ? uniform(-kPi, kPi) : uniform(-1.0, 1.0);
      c.state.v[k] = uniform(-2.0, 2.0);
      c.state.a[k] = uniform(-5.0, 5.0);
    }
    if (moving_last && std::abs(c.state.v[n - 1]) < 0.5) c.state.v[n - 1] = c.state.v[n - 1] < 0 ? -1.5 : 1.5;
  }

  void finish(Case& c) {
    for (int k = 0; k < c.model.n_axes(); ++k) {
      const int nb = integer(1, 3);
      for (int i = 0; i < nb; ++i) add_body(c, k);
    }
    c.model.gravity = 9.81;
    finalize_model(c.model);
  }

  Case general(int index) {
    Case c;
    c.label = "general #" + std::to_string(index);
    const int n = integer(1, 6);
    for (int k = 0; k < n; ++k) add_axis(c, coin() ? AxisKind::rotary : AxisKind::linear, unit(), point(1.5));
    finish(c);
    random_state(c);
    return c;
  }

  // the FP4 layout: X, Y, Z linear, C rotary about the vertical, turning
  Case fp4_like(int index) {
    Case c;
    c.label = "FP4-like #" + std::to_string(index);
    add_axis(c, AxisKind::linear, Vector3::UnitX(), Vector3::Zero());
    add_axis(c, AxisKind::linear, Vector3::UnitY(), Vector3::Zero());
    add_axis(c, AxisKind::linear, Vector3::UnitZ(), Vector3::Zero());
    add_axis(c, AxisKind::rotary, coin() ? Vector3::UnitZ() : Vector3(-Vector3::UnitZ()), point(1.5));
    finish(c);
    random_state(c, /*moving_last=*/true);
    return c;
  }

 private:
  std::mt19937 rng_;
};

Case one_axis_case(AxisKind kind, const Vector3& direction, const Vector3& com, double mass) {
  Case c;
  c.label = "hand case";
  Axis a;
  a.name = "A0";
  a.kind = kind;
  a.direction = direction;
  c.model.axes.push_back(a);
  Body b;
  b.name = "b0";
  b.mass = mass;
  b.com = com;
  Principal p;
  p.diag = Vector3(1, 2, 2.5);
  b.inertia = p.diag.asDiagonal();
  c.model.bodies.push_back(b);
  c.principal.push_back(p);
  c.model.gravity = 9.81;
  finalize_model(c.model);
  c.state = State::rest(c.model);
  return c;
}

// ---------------------------------------------------------------------------------------------

// pins MuJoCo's conventions: a 10 kg body at rest on a vertical slide
TEST(MujocoCrosscheck, VerticalSlideAtRestPinsConventions) {
  const Case c = one_axis_case(AxisKind::linear, Vector3::UnitZ(), Vector3(0.3, -0.2, 0.5), 10.0);
  Data data(c.model);
  evaluate_loads(c.model, c.state, data);
  EXPECT_NEAR(data.axis[0].centre_load_W.force.x(), 0.0, 1e-12);
  EXPECT_NEAR(data.axis[0].centre_load_W.force.y(), 0.0, 1e-12);
  EXPECT_NEAR(data.axis[0].centre_load_W.force.z(), -98.1, 1e-12);
  EXPECT_NEAR(data.axis[0].drive, 98.1, 1e-12);

  MjModelPtr m = load_mjcf(build_mjcf(c));
  ASSERT_TRUE(m);
  MjDataPtr d(mj_makeData(m.get()));
  mj_inverse(m.get(), d.get());
  mj_rnePostConstraint(m.get(), d.get());
  const int b = mj_name2id(m.get(), mjOBJ_BODY, "L0");
  ASSERT_EQ(b, 1);
  EXPECT_EQ(m->body_rootid[b], b);
  EXPECT_NEAR(d->qfrc_inverse[0], 98.1, 1e-12);  // the drive pushes up
  // [torque; force]: the parent holds the body up, torque about subtree_com (= the mass centre) 0
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(d->cfrc_int[6 * b + i], 0.0, 1e-12) << i;
  EXPECT_NEAR(d->cfrc_int[6 * b + 3], 0.0, 1e-12);
  EXPECT_NEAR(d->cfrc_int[6 * b + 4], 0.0, 1e-12);
  EXPECT_NEAR(d->cfrc_int[6 * b + 5], 98.1, 1e-12);
  EXPECT_NEAR(d->subtree_com[3 * b + 0], 0.3, 1e-15);
  EXPECT_NEAR(d->subtree_com[3 * b + 1], -0.2, 1e-15);
  EXPECT_NEAR(d->subtree_com[3 * b + 2], 0.5, 1e-15);

  const Errors e = crosscheck(c);
  EXPECT_LT(e.max(), kTol);
}

// pins the sign of a rotary drive and the moment reduction: 10 kg at x = 1 m on a horizontal
// hinge about +Y through the origin; gravity turns it about +Y, the drive holds it with -98.1 N*m
TEST(MujocoCrosscheck, HorizontalHingeAtRestPinsSigns) {
  Case c = one_axis_case(AxisKind::rotary, Vector3::UnitY(), Vector3(1, 0, 0), 10.0);
  Data data(c.model);
  evaluate_loads(c.model, c.state, data);
  EXPECT_NEAR(data.axis[0].centre_load_W.moment.y(), 98.1, 1e-12);
  EXPECT_NEAR(data.axis[0].drive, -98.1, 1e-12);
  const MjResult mj = run_mujoco(c);
  ASSERT_EQ(mj.qfrc.size(), 1u);
  EXPECT_NEAR(mj.qfrc[0], -98.1, 1e-12);
  EXPECT_NEAR(mj.centre_load[0].moment.y(), 98.1, 1e-12);
  const Errors e = crosscheck(c);
  EXPECT_LT(e.max(), kTol);
}

TEST(MujocoCrosscheck, RandomChainsMatchInverseDynamics) {
  Generator gen(20240611u);
  std::vector<Case> cases;
  for (int i = 0; i < 60; ++i) cases.push_back(gen.general(i));
  for (int i = 0; i < 20; ++i) cases.push_back(gen.fp4_like(i));
  Errors worst;
  int rotary_axes = 0, linear_axes = 0, fixed_centres = 0;
  for (const Case& c : cases) {
    const Errors e = crosscheck(c);
    worst.drive = std::max(worst.drive, e.drive);
    worst.wrench = std::max(worst.wrench, e.wrench);
    worst.centre = std::max(worst.centre, e.centre);
    worst.com = std::max(worst.com, e.com);
    for (const Axis& a : c.model.axes) {
      (a.kind == AxisKind::rotary ? rotary_axes : linear_axes) += 1;
      fixed_centres += a.centre_moves ? 0 : 1;
    }
  }
  EXPECT_GT(rotary_axes, 20);
  EXPECT_GT(linear_axes, 20);
  EXPECT_GT(fixed_centres, 20);
  std::printf(
      "[ crosscheck ] %zu chains (%d linear, %d rotary axes); max relative error: drive %.3g, "
      "centre load %.3g, p_WO %.3g, mass centres %.3g\n",
      cases.size(), linear_axes, rotary_axes, worst.drive, worst.wrench, worst.centre, worst.com);
  RecordProperty("max_rel_error", num(worst.max()));
}

}  // namespace
}  // namespace gantry
