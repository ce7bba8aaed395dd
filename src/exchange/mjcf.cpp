#include "gantry/exchange/mjcf.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

namespace gantry {
namespace {

std::string num(double x) { return fmt::format("{}", x); }  // shortest round-trip form
std::string vec(const Vector3& v) { return fmt::format("{} {} {}", v.x(), v.y(), v.z()); }

// MuJoCo needs an inertia on every body: a point mass gets that of a sphere of 1 um radius's order
constexpr double kPointInertiaLength = 1e-6;  // [m]

// the principal moments and the principal axes' orientation (w x y z, a proper rotation): given to
// MuJoCo as diaginertia and quat, which it takes as they are (a fullinertia it would diagonalise
// itself, to some 1e-8)
std::pair<Vector3, Eigen::Quaterniond> principal(double mass, const Matrix3& inertia) {
  Eigen::SelfAdjointEigenSolver<Matrix3> eig(inertia);
  Matrix3 R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  const double least = mass * kPointInertiaLength * kPointInertiaLength;
  return {eig.eigenvalues().cwiseMax(least), Eigen::Quaterniond(R).normalized()};
}

// the radius of a steel sphere of that mass, at least 10 mm: only to see the body by
double sphere_radius(double mass) {
  constexpr double kSteel = 7850;  // [kg/m^3]
  return std::max(0.01, std::cbrt(3 * mass / (4 * std::numbers::pi * kSteel)));
}

void inertial(tinyxml2::XMLPrinter& p, double mass, const Vector3& com, const Matrix3& inertia) {
  const auto [moments, q] = principal(mass, inertia);
  p.OpenElement("inertial");
  p.PushAttribute("pos", vec(com).c_str());
  p.PushAttribute("quat", fmt::format("{} {} {} {}", q.w(), q.x(), q.y(), q.z()).c_str());
  p.PushAttribute("mass", num(mass).c_str());
  p.PushAttribute("diaginertia", vec(moments).c_str());
  p.CloseElement();
}

}  // namespace

MjcfExport model_mjcf(const Model& model, bool payload) {
  MjcfExport out;
  std::set<std::string> body_names;
  for (const Body& b : model.bodies) body_names.insert(b.name);
  tinyxml2::XMLPrinter p;
  p.PushComment(
      " exported by gantry export --mjcf: every frame coincides with the world at the reference pose, qpos are "
      "the positions from it [m, rad]; one body per axis, its joint and motor named as the axis ");
  p.OpenElement("mujoco");
  p.PushAttribute("model", model.name.c_str());
  p.OpenElement("compiler");
  p.PushAttribute("angle", "radian");
  p.PushAttribute("inertiafromgeom", "false");
  p.PushAttribute("fusestatic", "false");
  p.CloseElement();
  p.OpenElement("option");
  p.PushAttribute("gravity", vec(model.gravity_W()).c_str());
  p.CloseElement();
  p.OpenElement("worldbody");
  for (int k = 0; k < model.n_axes(); ++k) {
    const Axis& a = model.axes[k];
    const std::string link = body_names.count(a.name) ? a.name + "_link" : a.name;
    body_names.insert(link);
    p.OpenElement("body");
    p.PushAttribute("name", link.c_str());
    p.PushAttribute("pos", "0 0 0");
    p.OpenElement("joint");
    p.PushAttribute("name", a.name.c_str());
    p.PushAttribute("type", a.kind == AxisKind::rotary ? "hinge" : "slide");
    p.PushAttribute("pos", vec(a.origin).c_str());
    p.PushAttribute("axis", vec(a.direction).c_str());
    p.PushAttribute("limited", "true");
    p.PushAttribute("range", fmt::format("{} {}", a.range_min, a.range_max).c_str());
    p.CloseElement();
    bool carries = false;
    for (const Body& b : model.bodies) {
      if (b.axis != k || (b.payload && !payload)) continue;
      carries = true;
      p.OpenElement("body");
      p.PushAttribute("name", b.name.c_str());
      p.PushAttribute("pos", "0 0 0");
      if (b.payload) p.PushComment(" payload ");
      inertial(p, b.mass, b.com, b.inertia);
      p.OpenElement("geom");
      p.PushAttribute("type", "sphere");
      p.PushAttribute("pos", vec(b.com).c_str());
      p.PushAttribute("size", num(sphere_radius(b.mass)).c_str());
      p.PushAttribute("contype", "0");
      p.PushAttribute("conaffinity", "0");
      p.CloseElement();
      p.CloseElement();
    }
    if (!carries) {
      inertial(p, kMjcfEmptyLinkMass, a.centre_at, kMjcfEmptyLinkInertia * Matrix3::Identity());
      out.notes.push_back(fmt::format(
          "axis '{}' carries no body: MuJoCo needs a mass on each moving body, it gets {:g} kg at its centre", a.name,
          kMjcfEmptyLinkMass));
    }
  }
  for (int k = 0; k < model.n_axes(); ++k) p.CloseElement();
  p.CloseElement();  // worldbody
  p.OpenElement("actuator");
  for (const Axis& a : model.axes) {
    p.OpenElement("motor");
    p.PushAttribute("name", a.name.c_str());
    p.PushAttribute("joint", a.name.c_str());
    p.PushAttribute("gear", "1");
    p.CloseElement();
  }
  p.CloseElement();
  p.CloseElement();  // mujoco
  out.xml = p.CStr();
  if (model.friction > 0)
    out.notes.push_back(
        fmt::format("the guides' friction ({:g}) is not in the MJCF: its drive forces are without it, "
                    "as gantry's drive forces are (friction_N apart)",
                    model.friction));
  if (!model.loads.empty())
    out.notes.push_back(
        fmt::format("the scenario's {} [[force]] load{} not in the MJCF (MuJoCo applies such forces "
                    "at run time, xfrc_applied)",
                    model.loads.size(), model.loads.size() == 1 ? " is" : "s are"));
  return out;
}

}  // namespace gantry
