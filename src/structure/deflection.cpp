#include "gantry/structure/deflection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "gantry/loads/evaluate.hpp"
#include "gantry/loads/kinematics.hpp"
#include "gantry/structure/beam.hpp"
#include "gantry/structure/vibration.hpp"

namespace gantry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNoLength = 1e-9;  // a cantilever shorter than this [m] does not bend

// The two transverse directions of a member along d (world, at the reference pose): the world
// axes other than the one closest to d, in x, y, z order, made normal to d. I_bending[0] is
// about the first, I_bending[1] about the second.
std::array<Vector3, 2> transverse_axes(const Vector3& d) {
  int closest = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(d[c]) > std::abs(d[closest])) closest = c;
  std::array<Vector3, 2> e;
  int i = 0;
  for (int c = 0; c < 3; ++c) {
    if (c == closest) continue;
    const Vector3 u = Vector3::Unit(c);
    e[static_cast<size_t>(i++)] = (u - u.dot(d) * d).normalized();
  }
  return e;
}

const LumpedBody& link_body(const Axis& axis, bool payload) { return payload ? axis.carried_all : axis.carried; }

// the mass of the bodies that links from..n-1 carry [kg]
double mass_outboard(const Model& model, int from, bool payload) {
  double m = 0;
  for (int j = from; j < model.n_axes(); ++j) m += link_body(model.axes[j], payload).mass;
  return m;
}

// What the member of axis k carries (docs/theory.md): a supported rail the load of axis k's
// carriage on it at its calculus centre; a cantilever (axis k's moving element) the load of the
// next axis' support at that axis' centre and its own link's bodies at their centre of mass.
std::vector<MemberLoad> member_loads(const Model& model, const Data& data, const State& state, int k,
                                     const Vector3& p_O, const Vector3& d, const Vector3& along, double origin_at) {
  const Axis& axis = model.axes[k];
  std::vector<MemberLoad> loads;
  if (axis.structure->support != BeamSupport::cantilever) {
    const Wrench& w = data.axis[k].centre_load_W;
    loads.push_back({origin_at, w.force, w.moment.dot(d), Vector3::Zero(), mass_outboard(model, k, state.payload)});
    return loads;
  }
  // a wrench at p as the member's section at p carries it: its moment about the member's axis
  // line, and the rest of its moment about the section's centre
  const auto on_section = [&](const Wrench& w_at_p, const Vector3& p, double mass) {
    const double s = (p - p_O).dot(along);
    const Vector3 c = p_O + s * along;  // the section's centre
    const Vector3 m = (p - c).cross(w_at_p.force) + w_at_p.moment;
    return MemberLoad{s, w_at_p.force, m.dot(d), m - m.dot(d) * d, mass};
  };
  if (k + 1 < model.n_axes())
    loads.push_back(
        on_section(data.axis[k + 1].centre_load_W, data.axis[k + 1].p_WO, mass_outboard(model, k + 1, state.payload)));
  const LumpedBody& own = link_body(axis, state.payload);
  if (own.mass > 0 || data.link_load_W[k].force.norm() > 0) {
    const Vector3 p = link_point_W(data, k, own.com);
    loads.push_back(on_section(shifted(data.link_load_W[k], p), p, own.mass));
  }
  return loads;
}

}  // namespace

Vector3 tool_point_ref(const Model& model) {
  if (model.tool_at) return *model.tool_at;
  for (const Body& b : model.bodies)
    if (b.payload) return b.com;
  return model.axes.back().carried_all.com;
}

bool has_structure(const Model& model) {
  return std::any_of(model.axes.begin(), model.axes.end(), [](const Axis& a) { return a.structure.has_value(); });
}

StructureResponse member_deflections(const Model& model, const Data& data, const State& state) {
  StructureResponse out;
  if (model.requirements) out.damping = model.requirements->damping;
  const int n = model.n_axes();
  out.axis.resize(static_cast<size_t>(n));
  out.p_tool_W = link_point_W(data, n - 1, tool_point_ref(model));
  for (int k = 0; k < n; ++k) {
    const Axis& axis = model.axes[k];
    if (!axis.structure) continue;
    const AxisStructure& st = *axis.structure;
    MemberResponse& r = out.axis[static_cast<size_t>(k)];
    r.present = true;
    // the member's frame: its axis through the calculus centre, turned with the axis' link
    const Matrix3& R = data.link_pose_W[k].R;
    const Vector3 d = R * axis.direction;
    const std::array<Vector3, 2> e_ref = transverse_axes(axis.direction);
    const std::array<Vector3, 2> e = {R * e_ref[0], R * e_ref[1]};
    const Vector3& p_O = data.axis[k].p_WO;
    const Vector3 r_tool = out.p_tool_W - p_O;
    // the beam's coordinate: from the clamp towards the tool, or from the first support of a
    // span centred on the middle of the axis' travel
    Vector3 along = d;
    double origin_at = 0;
    if (st.support == BeamSupport::cantilever) {
      if (r_tool.dot(d) < 0) along = -d;
      r.length = std::abs(r_tool.dot(d));
    } else {
      r.length = st.length;
      origin_at = st.length / 2 + state.q[k] - (axis.range_min + axis.range_max) / 2;
    }
    r.loads = member_loads(model, data, state, k, p_O, d, along, origin_at);
    if (r.length < kNoLength) {
      r.first_Hz = kInf;
      continue;
    }
    const double L = r.length;
    // where the tool point's displacement is read: a cantilever's free end; the carriage on a
    // supported span (everything outboard moves with it)
    const double x = st.support == BeamSupport::cantilever ? L : std::clamp(origin_at, 0.0, L);
    double f_min = kInf;
    for (int plane = 0; plane < 2; ++plane) {
      // a force along e[1 - plane] bends the member about e[plane]
      const Beam beam{st.support, st.E, st.I_bending[static_cast<size_t>(plane)], st.mass_per_length, L};
      const Vector3& towards = e[static_cast<size_t>(1 - plane)];
      double w = 0;
      for (const MemberLoad& l : r.loads) {
        const double a = std::clamp(l.at, 0.0, L);
        w += beam_deflection(beam, l.force_W.dot(towards), a, x);
        // a cantilever's bending moment M about e[plane] at a: the tip moves M a (2L - a) / 2EI
        // along e[plane] x along (M L^2 / 2EI for a tip moment)
        if (st.support == BeamSupport::cantilever) {
          const Vector3& about = e[static_cast<size_t>(plane)];
          r.tool_W += l.bending_W.dot(about) * a * (2 * L - a) / (2 * st.E * beam.I) * about.cross(along);
        }
      }
      r.tool_W += w * towards;
      // Rayleigh with the static shape of a point load at x: the stiffness there, the member's
      // effective mass, each carried mass weighted by the shape's square at its point
      const double unit = beam_deflection(beam, 1, x, x);
      if (!(unit > 0)) continue;  // a carriage over a support does not move
      double m = beam_effective_mass(beam, x);
      if (plane == 0) r.effective_mass = m;
      for (const MemberLoad& l : r.loads) {
        const double phi = beam_deflection(beam, 1, x, std::clamp(l.at, 0.0, L)) / unit;
        m += l.mass * phi * phi;
      }
      const double f = m > 0 ? std::sqrt(1 / unit / m) / (2 * std::numbers::pi) : kInf;
      f_min = std::min(f_min, f);
    }
    r.first_Hz = f_min;
    // torsion: a twist theta about the member's axis turns the tool point about it
    if (st.G_J > 0) {
      double theta = 0;
      for (const MemberLoad& l : r.loads) {
        const double a = std::clamp(l.at, 0.0, L);
        theta += st.support == BeamSupport::cantilever ? l.torque * a / st.G_J : l.torque * a * (L - a) / (st.G_J * L);
      }
      r.tool_W += theta * d.cross(r_tool - r_tool.dot(d) * d);
    }
    out.total_W += r.tool_W;
  }
  return out;
}

StructureResponse structure_response(const Model& model, const State& state) {
  Data data(model);
  evaluate_loads(model, state, data);
  StructureResponse out = member_deflections(model, data, state);
  State rest = state;
  std::fill(rest.v.begin(), rest.v.end(), 0.0);
  std::fill(rest.a.begin(), rest.a.end(), 0.0);
  evaluate_loads(model, rest, data);
  const StructureResponse at_rest = member_deflections(model, data, rest);
  const double band = model.requirements ? model.requirements->settle_to : 0;
  for (size_t k = 0; k < out.axis.size(); ++k) {
    MemberResponse& r = out.axis[k];
    if (!r.present) continue;
    r.settling_amplitude = (r.tool_W - at_rest.axis[k].tool_W).norm();
    if (band > 0 && std::isfinite(r.first_Hz) && r.first_Hz > 0) {
      const Oscillator o{r.first_Hz, out.damping};
      r.settling_s = settling_time(ResidualVibration{0, 0, r.settling_amplitude}, o, band);
    }
  }
  return out;
}

WorstDeflection worst_deflection(const Model& model) {
  WorstDeflection out;
  const int n = model.n_axes();
  Data data(model);
  const double band = model.requirements ? model.requirements->settle_to : 0;
  const double zeta = model.requirements ? model.requirements->damping : 0.02;
  long poses = 1, signs = 1;
  for (int k = 0; k < n; ++k) poses *= 3, signs *= 2;
  State s = State::rest(model);
  out.axis_max.assign(static_cast<size_t>(n), 0.0);
  out.axis_max_at.assign(static_cast<size_t>(n), s);
  out.axis_min_Hz.assign(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  out.axis_min_Hz_at.assign(static_cast<size_t>(n), s);
  for (int payload = 1; payload >= 0; --payload) {
    s.payload = payload != 0;
    for (long p = 0; p < poses; ++p) {
      long code = p;
      for (int k = 0; k < n; ++k, code /= 3) {
        const Axis& a = model.axes[k];
        const double at[3] = {a.range_min, (a.range_min + a.range_max) / 2, a.range_max};
        s.q[k] = at[code % 3];
      }
      std::fill(s.a.begin(), s.a.end(), 0.0);
      evaluate_loads(model, s, data);
      const StructureResponse rest = member_deflections(model, data, s);
      for (long sg = 0; sg < signs; ++sg) {
        for (int k = 0; k < n; ++k) {
          const Axis& a = model.axes[k];
          s.a[k] = ((sg >> k) & 1 ? -1 : 1) * std::max(a.a_max, a.d_max);
        }
        evaluate_loads(model, s, data);
        const StructureResponse r = member_deflections(model, data, s);
        ++out.states;
        if (r.total_W.norm() > out.total) out.total = r.total_W.norm(), out.state = s;
        for (size_t k = 0; k < r.axis.size(); ++k) {
          const MemberResponse& m = r.axis[k];
          if (!m.present) continue;
          if (m.tool_W.norm() > out.axis_max[k]) out.axis_max[k] = m.tool_W.norm(), out.axis_max_at[k] = s;
          if (m.first_Hz < out.axis_min_Hz[k]) out.axis_min_Hz[k] = m.first_Hz, out.axis_min_Hz_at[k] = s;
        }
        if (!(band > 0)) continue;
        for (size_t k = 0; k < r.axis.size(); ++k) {
          const MemberResponse& m = r.axis[k];
          if (!m.present || !std::isfinite(m.first_Hz) || !(m.first_Hz > 0)) continue;
          const double amplitude = (m.tool_W - rest.axis[k].tool_W).norm();
          const double t = settling_time(ResidualVibration{0, 0, amplitude}, Oscillator{m.first_Hz, zeta}, band);
          if (t > out.settling_s || out.settling_axis < 0)
            out.settling_s = t, out.settling_axis = static_cast<int>(k), out.settling_state = s;
        }
      }
    }
  }
  return out;
}

}  // namespace gantry
