#include "gantry/io/writer.hpp"

#include <fmt/format.h>

namespace gantry {
namespace {

// shortest text that reads back to the same double (fmt's default), with the SI unit
std::string q(double v, const char* unit) { return fmt::format("\"{} {}\"", v, unit); }

std::string vec(const Vector3& v, const char* unit) {
  return fmt::format("[{}, {}, {}]", q(v.x(), unit), q(v.y(), unit), q(v.z(), unit));
}

std::string dir(const Vector3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

std::string shape_toml(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::point:
      return "{ point = {} }";
    case Shape::Kind::solid_cylinder:
      return fmt::format("{{ solid_cylinder = {{ radius = {}, length = {} }} }}", q(s.radius, "m"), q(s.length, "m"));
    case Shape::Kind::disc:
      return fmt::format("{{ disc = {{ radius = {}, thickness = {} }} }}", q(s.radius, "m"), q(s.length, "m"));
    case Shape::Kind::ring:
      return fmt::format("{{ ring = {{ outer_radius = {}, inner_radius = {}, length = {} }} }}", q(s.radius, "m"),
                         q(s.inner_radius, "m"), q(s.length, "m"));
    case Shape::Kind::box:
      return fmt::format("{{ box = {{ size = {} }} }}", vec(s.size, "m"));
  }
  return "{ point = {} }";
}

}  // namespace

std::string general_form_toml(const Model& model) {
  std::string out;
  auto line = [&out](const std::string& s) { out += s + "\n"; };
  line(fmt::format("# {} in the general form, every value in SI units", model.name));
  line(fmt::format("name = \"{}\"", model.name));
  line(fmt::format("gravity = {}", q(model.gravity, "m/s^2")));
  line(fmt::format("friction = {}", model.friction));
  for (const Axis& a : model.axes) {
    const bool rot = a.kind == AxisKind::rotary;
    const char* pos = rot ? "rad" : "m";
    line("");
    line("[[axis]]");
    line(fmt::format("name = \"{}\"", a.name));
    line(fmt::format("kind = \"{}\"", rot ? "rotary" : "linear"));
    line(fmt::format("direction = {}", dir(a.direction)));
    if (rot) line(fmt::format("origin = {}", vec(a.origin, "m")));
    line(fmt::format("range = [{}, {}]", q(a.range_min, pos), q(a.range_max, pos)));
    line(fmt::format("v_max = {}", q(a.v_max, rot ? "rad/s" : "m/s")));
    line(fmt::format("a_max = {}", q(a.a_max, rot ? "rad/s^2" : "m/s^2")));
    if (a.d_max != a.a_max) line(fmt::format("d_max = {}", q(a.d_max, rot ? "rad/s^2" : "m/s^2")));
    line(fmt::format("centre = \"{}\"", a.centre_name));
    line(fmt::format("centre_at = {}", vec(a.centre_at, "m")));
    line(fmt::format("centre_moves = {}", a.centre_moves));
    for (const Roller& r : a.rollers) {
      line("[[axis.roller]]");
      line(fmt::format("name = \"{}\"", r.name));
      line(fmt::format("at = {}", vec(r.p_OR, "m")));
      line(fmt::format("radial = {}", dir(r.radial)));
      if (r.has_axial) line(fmt::format("axial = {}", dir(r.axial)));
      line(fmt::format("bilateral = {}", r.bilateral));
    }
    if (a.drive.count != 1 || a.drive.p_OD != Vector3::Zero()) {
      line("[axis.drive]");
      line(fmt::format("count = {}", a.drive.count));
      line(fmt::format("at = {}", vec(a.drive.p_OD, "m")));
    }
  }
  for (const Body& b : model.bodies) {
    line("");
    line("[[body]]");
    line(fmt::format("name = \"{}\"", b.name));
    if (!b.role.empty()) line(fmt::format("role = \"{}\"", b.role));
    line(fmt::format("axis = \"{}\"", model.axes[b.axis].name));
    line(fmt::format("mass = {}", q(b.mass, "kg")));
    line(fmt::format("com = {}", vec(b.com, "m")));
    const bool diagonal = (b.inertia - Matrix3(b.inertia.diagonal().asDiagonal())).norm() == 0;
    if (b.shape && diagonal && principal_inertia(*b.shape, b.mass) == b.inertia.diagonal()) {
      line(fmt::format("shape = {}", shape_toml(*b.shape)));
    } else if (b.inertia != Matrix3::Zero()) {
      // a general inertia has no key of its own yet: only its diagonal is written (see note below)
      line(fmt::format("inertia = {}", vec(b.inertia.diagonal(), "kg*m^2")));
    }
    if (b.payload) line("payload = true");
  }
  for (const ExternalLoad& e : model.loads) {
    line("");
    line("[[force]]");
    line(fmt::format("body = \"{}\"", model.bodies[e.body].name));
    line(fmt::format("at = {}", vec(e.point, "m")));
    line(fmt::format("force = {}", vec(e.force, "N")));
    line(fmt::format("moment = {}", vec(e.moment, "N*m")));
  }
  return out;
}

}  // namespace gantry
