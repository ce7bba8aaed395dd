#include "gantry/exchange/urdf.hpp"

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "gantry/io/text_file.hpp"
#include "gantry/io/writer.hpp"
#include "gantry/model/finalize.hpp"
#include "gantry/model/inertia.hpp"

namespace gantry {
namespace {

constexpr int kMaxAxes = 6;

// urdfdom reports through console_bridge; its errors are collected for the message
class Collect : public console_bridge::OutputHandler {
 public:
  Collect() { console_bridge::useOutputHandler(this); }
  ~Collect() override { console_bridge::restorePreviousOutputHandler(); }
  Collect(const Collect&) = delete;
  Collect& operator=(const Collect&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

// Where each element was written: urdfdom keeps no positions, so the document is read once by
// TinyXML (the parser urdfdom uses) for them.
struct Elements {
  std::map<std::string, const TiXmlElement*> joints, links;
};

struct Frame {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  Frame operator*(const Frame& b) const { return {R * b.R, R * b.p + p}; }
};

Frame frame_of(const urdf::Pose& pose) {
  const urdf::Rotation& q = pose.rotation;
  return {Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix(),
          Vector3(pose.position.x, pose.position.y, pose.position.z)};
}

class Importer {
 public:
  Importer(std::string_view xml, const std::string& file) : text_(xml), file_(file) {}

  UrdfImport run() {
    parse_positions();
    const urdf::ModelInterfaceSharedPtr model = parse_model();
    out_.robot_name = model->getName();
    out_.file = file_;
    const urdf::LinkConstSharedPtr root = model->getRoot();
    if (!root) throw InputError({file_, 0, 0}, "no root link, expected a tree of links");
    out_.root_link = root->name;
    visit(*model, *root, Frame{}, -1, "");
    if (out_.axes.empty())
      throw InputError(at(robot_),
                       "no prismatic or revolute joint that could be mapped, expected at least one to become an axis");
    return out_;
  }

 private:
  SourcePosition at(const TiXmlElement* e) const {
    if (!e) return {file_, 0, 0};
    return {file_, e->Row(), e->Column()};
  }
  const TiXmlElement* joint_element(const std::string& name) const {
    const auto it = elements_.joints.find(name);
    return it == elements_.joints.end() ? nullptr : it->second;
  }
  const TiXmlElement* link_element(const std::string& name) const {
    const auto it = elements_.links.find(name);
    return it == elements_.links.end() ? nullptr : it->second;
  }
  // the first child element of that name, or the element itself
  static const TiXmlElement* part(const TiXmlElement* e, const char* name) {
    if (!e) return nullptr;
    const TiXmlElement* c = e->FirstChildElement(name);
    return c ? c : e;
  }
  void note(const TiXmlElement* e, const std::string& text) {
    out_.notes.push_back(fmt::format("{}: note: {}", to_string(at(e)), text));
  }

  // the XML, its <robot>, every <joint> and <link> with its position; a closed chain (a link that
  // is the child of two joints) is cut open at the later joints, which are noted and dropped
  void parse_positions() {
    doc_.SetTabSize(1);  // columns in characters, as the scenario's
    doc_.Parse(text_.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc_.Error()) {
      const int row = std::max(doc_.ErrorRow(), 1), col = std::max(doc_.ErrorCol(), 1);
      std::string what = doc_.ErrorDesc();
      while (!what.empty() && what.back() == '.') what.pop_back();
      throw InputError({file_, row, col}, fmt::format("XML: {}, expected a well-formed URDF", what));
    }
    robot_ = doc_.RootElement();
    if (!robot_) throw InputError({file_, 0, 0}, "no root element, expected <robot>");
    if (robot_->ValueStr() != "robot")
      throw InputError(at(robot_), fmt::format("root element <{}>, expected <robot>", robot_->ValueStr()));
    std::map<std::string, std::string> parent_joint;  // child link -> the first joint that names it
    std::vector<TiXmlElement*> cut;
    for (TiXmlElement* e = robot_->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->ValueStr();
      if (tag.rfind("xacro:", 0) == 0)
        throw InputError(at(e), fmt::format("<{}> is xacro, expected plain URDF (expand it with xacro first)", tag));
      const char* name = e->Attribute("name");
      if (!name) continue;                                           // urdfdom reports it
      if (tag == "link") elements_.links.insert_or_assign(name, e);  // a name given twice: at the later
      if (tag != "joint") continue;
      elements_.joints.insert_or_assign(name, e);
      const TiXmlElement* child = e->FirstChildElement("child");
      const char* child_link = child ? child->Attribute("link") : nullptr;
      if (!child_link) continue;
      const auto [it, first] = parent_joint.emplace(child_link, name);
      if (!first) {
        note(e, fmt::format("joint '{}' closes a chain (link '{}' is already the child of joint '{}'): left out, "
                            "a closed chain's loads need its own analysis",
                            name, child_link, it->second));
        cut.push_back(e);
      }
    }
    for (TiXmlElement* e : cut) {
      elements_.joints.erase(e->Attribute("name"));
      robot_->RemoveChild(e);
    }
  }

  urdf::ModelInterfaceSharedPtr parse_model() {
    TiXmlPrinter printer;
    doc_.Accept(&printer);
    urdf::ModelInterfaceSharedPtr model;
    std::vector<std::string> errors;
    {
      Collect collect;
      try {
        model = urdf::parseURDF(printer.Str());
      } catch (const std::exception& e) {
        collect.errors.push_back(e.what());
      }
      errors = collect.errors;
    }
    if (model) return model;
    // urdfdom names the joint or link in brackets or quotes: the message points at it where it does
    const TiXmlElement* where = nullptr;
    std::string joined;
    for (std::string m : errors) {
      while (!m.empty() && (m.back() == '.' || m.back() == ' ')) m.pop_back();
      joined += (joined.empty() ? "" : "; ") + m;
      for (const auto& [open, close] : {std::pair('[', ']'), std::pair('\'', '\'')}) {
        for (size_t a = m.find(open); !where && a != std::string::npos; a = m.find(open, a + 1)) {
          const size_t b = m.find(close, a + 1);
          if (b == std::string::npos) break;
          const std::string name = m.substr(a + 1, b - a - 1);
          where = joint_element(name);
          if (!where) where = link_element(name);
          if (close == '\'') a = b;  // a quote closes what it opened
        }
      }
    }
    throw InputError(where ? at(where) : SourcePosition{file_, 0, 0},
                     fmt::format("urdfdom: {}, expected a URDF that urdfdom reads",
                                 joined.empty() ? "it could not read the robot" : joined));
  }

  // the link's body, on axis `axis` (-1: the base), its frame F_W at the reference pose
  void add_body(const urdf::Link& link, const Frame& F_W, int axis, const std::string& joint) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    const TiXmlElement* e = link_element(link.name);
    const TiXmlElement* inertial = part(e, "inertial");
    if (!(in.mass >= 0) || !std::isfinite(in.mass))
      throw InputError(at(part(inertial, "mass")),
                       fmt::format("link '{}': mass {:g} kg, expected a mass >= 0", link.name, in.mass));
    if (in.mass == 0) return;
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!is_rigid_body_inertia(I)) {
      const Vector3 m = principal_moments(I);
      throw InputError(at(part(inertial, "inertia")),
                       fmt::format("link '{}': no body has this inertia (principal moments {:.6g}, {:.6g}, {:.6g} "
                                   "kg*m^2), expected principal moments >= 0, each at most the sum of the other two",
                                   link.name, m.x(), m.y(), m.z()));
    }
    if (axis < 0) {
      note(e, fmt::format("link '{}' rests on the base (no moving joint between it and the root): its {:g} kg load "
                          "no axis and are left out",
                          link.name, in.mass));
      return;
    }
    const Frame F_WI = F_W * frame_of(in.origin);
    ImportedBody b;
    b.body.name = link.name;
    b.body.axis = axis;
    b.body.mass = in.mass;
    b.body.com = F_WI.p;
    b.body.inertia = F_WI.R * I * F_WI.R.transpose();
    b.body.inertia = 0.5 * (b.body.inertia + b.body.inertia.transpose()).eval();
    b.joint = joint;
    b.source = at(e);
    b.body.source = b.source;
    out_.bodies.push_back(b);
  }

  // the joint's axis, the next of the chain: or an error where the chain branches
  int add_axis(const urdf::Joint& j, const Frame& F_WJ, int parent_axis) {
    const TiXmlElement* e = joint_element(j.name);
    const int n = static_cast<int>(out_.axes.size());
    if (parent_axis != n - 1) {
      const std::string on = parent_axis < 0 ? "the base" : fmt::format("axis '{}'", out_.axes[parent_axis].axis.name);
      throw InputError(at(e), fmt::format("joints '{}' and '{}' both move on {}, expected one serial chain of axes "
                                          "(each moving joint on the link of the one before it)",
                                          out_.axes[parent_axis + 1].axis.name, j.name, on));
    }
    if (n == kMaxAxes)
      throw InputError(at(e),
                       fmt::format("joint '{}' would be axis {}, expected at most {} axes", j.name, n + 1, kMaxAxes));
    const bool rotary = j.type == urdf::Joint::REVOLUTE;
    const Vector3 a(j.axis.x, j.axis.y, j.axis.z);
    if (!(a.norm() > 1e-12) || !a.allFinite())
      throw InputError(at(part(e, "axis")), fmt::format("joint '{}': axis {} {} {}, expected a nonzero direction",
                                                        j.name, a.x(), a.y(), a.z()));
    ImportedAxis ia;
    Axis& axis = ia.axis;
    axis.name = j.name;
    axis.centre_name = j.name;
    axis.kind = rotary ? AxisKind::rotary : AxisKind::linear;
    axis.direction = (F_WJ.R * a).normalized();
    axis.origin = rotary ? F_WJ.p : Vector3::Zero();
    axis.centre_at = F_WJ.p;
    ia.joint_type = rotary ? "revolute" : "prismatic";
    // urdfdom requires the limits of both kinds
    const urdf::JointLimits& lim = *j.limits;
    if (!(lim.lower <= lim.upper))
      throw InputError(at(part(e, "limit")), fmt::format("joint '{}': lower limit {:g} above upper limit {:g}, "
                                                         "expected lower <= upper",
                                                         j.name, lim.lower, lim.upper));
    axis.range_min = lim.lower;
    axis.range_max = lim.upper;
    ia.has_velocity = lim.velocity > 0 && std::isfinite(lim.velocity);
    axis.v_max = ia.has_velocity ? lim.velocity : rotary ? 2 * std::numbers::pi : 1.0;  // 360 deg/s, 1 m/s
    if (!ia.has_velocity)
      note(part(e, "limit"), fmt::format("joint '{}' gives no velocity limit: v_max is a placeholder", j.name));
    ia.effort = lim.effort > 0 && std::isfinite(lim.effort) ? lim.effort : 0;
    axis.a_max = axis.d_max = axis.v_max / kPlaceholderTacc;
    ia.source = at(e);
    axis.source = ia.source;
    out_.axes.push_back(ia);
    return n;
  }

  // why a joint that moves is taken as fixed, or "" for a joint that maps to an axis
  static std::string unmapped(const urdf::Joint& j) {
    switch (j.type) {
      case urdf::Joint::PRISMATIC:
      case urdf::Joint::REVOLUTE:
        if (j.mimic)
          return fmt::format("is a mimic joint (it follows joint '{}'): not an axis of its own", j.mimic->joint_name);
        return "";
      case urdf::Joint::CONTINUOUS:
        return "is continuous: not an axis (an axis needs a range)";
      case urdf::Joint::FLOATING:
        return "is floating: not an axis (a gantry's axes each move along or about one direction)";
      case urdf::Joint::PLANAR:
        return "is planar: not an axis (a gantry's axes each move along or about one direction)";
      default:
        return "";
    }
  }

  // depth first from the root, each link's children in the order of their joints in the file
  void visit(const urdf::ModelInterface& model, const urdf::Link& link, const Frame& F_W, int axis,
             const std::string& joint) {
    add_body(link, F_W, axis, joint);
    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      const TiXmlElement* ea = joint_element(a->name);
      const TiXmlElement* eb = joint_element(b->name);
      return std::pair(ea ? ea->Row() : 0, ea ? ea->Column() : 0) <
             std::pair(eb ? eb->Row() : 0, eb ? eb->Column() : 0);
    });
    for (const urdf::JointSharedPtr& j : children) {
      const urdf::LinkConstSharedPtr child = model.getLink(j->child_link_name);
      if (!child) continue;
      const Frame F_WJ = F_W * frame_of(j->parent_to_joint_origin_transform);
      const bool moves = j->type == urdf::Joint::PRISMATIC || j->type == urdf::Joint::REVOLUTE;
      const std::string why = unmapped(*j);
      if (!why.empty())
        note(joint_element(j->name),
             fmt::format("joint '{}' {}; its links are taken as fixed where the joint is at 0", j->name, why));
      if (moves && why.empty())
        visit(model, *child, F_WJ, add_axis(*j, F_WJ, axis), "");
      else
        visit(model, *child, F_WJ, axis, j->name);
    }
  }

  std::string text_;
  std::string file_;
  TiXmlDocument doc_;
  TiXmlElement* robot_ = nullptr;
  Elements elements_;
  UrdfImport out_;
};

std::string unquoted(const std::string& s) { return s.size() >= 2 ? s.substr(1, s.size() - 2) : s; }

// "  # text" after a line
std::string with_comment(const std::string& line, const std::string& comment) {
  constexpr size_t kColumn = 40;
  return line + std::string(line.size() < kColumn ? kColumn - line.size() : 1, ' ') + "# " + comment + "\n";
}

}  // namespace

UrdfImport import_urdf(std::string_view xml, const std::string& file) { return Importer(xml, file).run(); }

UrdfImport import_urdf_file(const std::string& path) {
  return import_urdf(read_text_file(path, "URDF", kMaxUrdfBytes), path);
}

Model model_of(const UrdfImport& u) {
  Model m;
  m.name = u.robot_name;
  m.source_file = u.file;
  for (const ImportedAxis& a : u.axes) m.axes.push_back(a.axis);
  for (const ImportedBody& b : u.bodies) m.bodies.push_back(b.body);
  finalize_model(m);
  return m;
}

std::string urdf_scenario_toml(const UrdfImport& u) {
  std::string out;
  out += fmt::format(
      "# Imported by `gantry import` from {}\n"
      "# (URDF robot '{}'): its prismatic and revolute joints as axes, its links' masses and inertias\n"
      "# as bodies, in the frame of its root link '{}' with every joint at 0 (the reference pose),\n"
      "# gravity along -Z. URDF carries no rollers, drives, calculus centres or accelerations: the lines\n"
      "# marked \"fill in\" are placeholders, values that load (t_acc, centre_at) or tables left\n"
      "# commented out (rollers, drive, payload). Until they are filled in, the loads are those of the\n"
      "# bodies alone, at the centres assumed (docs/robot-descriptions.md).\n",
      u.file, u.robot_name, u.root_link);
  if (!u.notes.empty()) {
    out += "#\n# Not mapped:\n";
    for (const std::string& n : u.notes) out += "#   " + n + "\n";
  }
  out += "\n";
  out += fmt::format("name = {}\n", written_string(u.robot_name.empty() ? u.file : u.robot_name));
  out += "gravity = \"9.81 m/s^2\"\n";
  const double kTacc = kPlaceholderTacc;
  for (size_t k = 0; k < u.axes.size(); ++k) {
    const ImportedAxis& ia = u.axes[k];
    const Axis& a = ia.axis;
    const bool rotary = a.kind == AxisKind::rotary;
    const char* pos = rotary ? "deg" : "mm";
    out += "\n[[axis]]\n";
    out += with_comment("name = " + written_string(a.name),
                        fmt::format("URDF joint '{}' ({}), line {}", a.name, ia.joint_type, ia.source.line));
    if (rotary) out += "kind = \"rotary\"\n";
    out += "direction = " + written_direction(a.direction) + "\n";
    if (rotary) out += "origin = " + written_vector(a.origin, "mm") + "\n";
    out += fmt::format("range = [{}, {}]\n", written_quantity(a.range_min, pos, a.range_max - a.range_min),
                       written_quantity(a.range_max, pos, a.range_max - a.range_min));
    const std::string v_max = "v_max = " + written_quantity(a.v_max, rotary ? "deg/s" : "m/s");
    out += ia.has_velocity ? v_max + "\n" : with_comment(v_max, "fill in: the URDF gives no velocity limit");
    out += with_comment(fmt::format("t_acc = {}", written_quantity(kTacc, "s")),
                        "fill in: URDF has no acceleration limit (or give a_max)");
    out += with_comment("centre_at = " + written_vector(a.centre_at, "mm"),
                        "fill in: the calculus centre; here the joint's origin");
    out += with_comment("# centre_moves = false", "fill in: where the rollers stay on the parent (a ram)");
    if (ia.effort > 0)
      out += fmt::format("# the URDF's effort limit: {} (for the sizing; not read here)\n",
                         unquoted(written_quantity(ia.effort, rotary ? "N*m" : "N")));
    out += "# fill in: each guide roller or carriage, and the drive (docs/input-format.md):\n";
    out += "# [[axis.roller]]\n# name = \"T1\"\n";
    out += with_comment("# at = [\"0 mm\", \"0 mm\", \"0 mm\"]", "relative to the centre");
    out += with_comment("# radial = [0, 0, 1]", "the direction it pushes the moving element");
    out += with_comment("# bilateral = false", "true: a carriage on a profile rail");
    out += "# [axis.drive]\n# count = 1\n";
    out += with_comment("# at = [\"0 mm\", \"0 mm\", \"0 mm\"]", "a point of its line of action");
  }
  const int outermost = static_cast<int>(u.axes.size()) - 1;
  for (const ImportedBody& ib : u.bodies) {
    const Body& b = ib.body;
    out += "\n[[body]]\n";
    out += with_comment("name = " + written_string(b.name),
                        ib.joint.empty() ? fmt::format("URDF link '{}', line {}", b.name, ib.source.line)
                                         : fmt::format("URDF link '{}', line {}, fixed by joint '{}'", b.name,
                                                       ib.source.line, ib.joint));
    out += "axis = " + written_string(u.axes[b.axis].axis.name) + "\n";
    out += "mass = " + written_quantity(b.mass, "kg") + "\n";
    out += "com = " + written_vector(b.com, "mm") + "\n";
    if (b.inertia != Matrix3::Zero()) {
      const Vector3 d = b.inertia.diagonal();
      out += "inertia = " + written_vector(d, "kg*m^2") + "\n";
      const Vector3 p(b.inertia(0, 1), b.inertia(0, 2), b.inertia(1, 2));
      if (p.norm() > 1e-12 * d.norm()) out += "inertia_products = " + written_vector(p, "kg*m^2", d.norm()) + "\n";
    }
    if (b.axis == outermost) out += with_comment("# payload = true", "fill in: on the object the robot handles");
  }
  return out;
}

}  // namespace gantry
