#include "gantry/present/envelope_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "json_parts.hpp"

namespace gantry {
namespace {

using nlohmann::json;

// shortest text that reads back to the same double
std::string exact(double v) { return fmt::format("{}", v == 0 ? 0.0 : v); }

bool exact_extreme(const Extreme& e, double scale) { return std::abs(e.bound - e.value) <= 1e-9 * scale + 1e-9; }

json envelope_json(const Model& model, const Envelope& env) {
  json qs = json::array();
  for (const QuantityEnvelope& q : env.quantities) {
    const double scale = std::max(std::abs(q.max.value), std::abs(q.min.value));
    json e = {{"quantity", q.name},
              {"unit", q.unit},
              {"max", q.max.value},
              {"min", q.min.value},
              {"max_at", configuration_json(model, q.max.at)},
              {"min_at", configuration_json(model, q.min.at)},
              {"max_bound", q.max.bound},
              {"min_bound", q.min.bound},
              {"exact", exact_extreme(q.max, scale) && exact_extreme(q.min, scale)},
              {"max_command", "gantry loads " + loads_arguments(model, q.max.at)},
              {"min_command", "gantry loads " + loads_arguments(model, q.min.at)}};
    if (q.kind == QuantityKind::roller_radial) e["lift_off"] = q.lift_off;
    if (q.kind == QuantityKind::drive) e["reverses"] = q.reverses;
    qs.push_back(e);
  }
  return {{"scenario", model.name},
          {"quantities", qs},
          {"warnings", env.warnings},
          {"search", {{"evaluations", env.evaluations}, {"boxes", env.boxes}}}};
}

std::string envelope_csv(const Model& model, const Envelope& env) {
  std::string out = "quantity,unit,max,min,max_bound,min_bound,lift_off,max_at,min_at\n";
  for (const QuantityEnvelope& q : env.quantities)
    out += fmt::format("{},{},{},{},{},{},{},\"{}\",\"{}\"\n", q.name, q.unit, exact(q.max.value), exact(q.min.value),
                       exact(q.max.bound), exact(q.min.bound), q.lift_off ? 1 : 0, loads_arguments(model, q.max.at),
                       loads_arguments(model, q.min.at));
  return out;
}

// a configuration in a few words: the axes that are not at rest or at the reference
std::string brief(const Model& model, const State& s) {
  std::string out;
  for (int k = 0; k < model.n_axes(); ++k) {
    const bool rot = model.axes[k].kind == AxisKind::rotary;
    std::string part =
        fmt::format("{}{:.0f}{}", model.axes[k].name, rot ? s.q[k] * 180 / M_PI : s.q[k] * 1e3, rot ? "deg" : "mm");
    if (s.a[k] != 0) part += fmt::format(" a{:+.3g}", s.a[k]);
    if (s.v[k] != 0) part += fmt::format(" v{:+.3g}", s.v[k]);
    out += (out.empty() ? "" : ", ") + part;
  }
  if (!s.payload) out += ", no payload";
  return out;
}

std::string envelope_table(const Model& model, const Envelope& env) {
  std::string s = fmt::format("{}: load envelope over the whole configuration space\n\n", model.name);
  s +=
      fmt::format("{:<30}{:>5}{:>13}{:>13}  {}\n", "quantity", "unit", "min", "max", "flags; configuration of the max");
  for (const QuantityEnvelope& q : env.quantities) {
    const double scale = std::max(std::abs(q.max.value), std::abs(q.min.value));
    std::string flags;
    if (q.lift_off) flags += "lift-off ";
    if (q.reverses) flags += "reverses ";
    if (!exact_extreme(q.max, scale) || !exact_extreme(q.min, scale))
      flags += fmt::format("(bounds {:.1f}..{:.1f}) ", q.min.bound, q.max.bound);
    // rounding residue (1e-13 N) would print as "-0.0"
    const auto shown = [](double v) { return std::abs(v) < 0.05 ? 0.0 : v; };
    s += fmt::format("{:<30}{:>5}{:>13.1f}{:>13.1f}  {}{}\n", q.name, q.unit, shown(q.min.value), shown(q.max.value),
                     flags, brief(model, q.max.at));
  }
  s += fmt::format(
      "\n{} load evaluations, {} search boxes. Accelerations in m/s^2 or rad/s^2, speeds in m/s or "
      "rad/s. Rerun an extreme with the command in --format json (max_command).\n",
      env.evaluations, env.boxes);
  return s;
}

}  // namespace

json configuration_json(const Model& model, const State& s) {
  json at = json::object(), accel = json::object(), vel = json::object();
  for (int k = 0; k < model.n_axes(); ++k) {
    const std::string& name = model.axes[k].name;
    at[name] = s.q[k] == 0 ? 0.0 : s.q[k];
    accel[name] = s.a[k] == 0 ? 0.0 : s.a[k];
    vel[name] = s.v[k] == 0 ? 0.0 : s.v[k];
  }
  return {{"at", at}, {"accel", accel}, {"vel", vel}, {"payload", s.payload}};
}

std::string loads_arguments(const Model& model, const State& s) {
  std::string at, accel, vel;
  for (int k = 0; k < model.n_axes(); ++k) {
    const bool rot = model.axes[k].kind == AxisKind::rotary;
    const std::string& name = model.axes[k].name;
    at += fmt::format("{}{}={}{}", at.empty() ? "" : ",", name, exact(s.q[k]), rot ? "rad" : "m");
    accel += fmt::format("{}{}={}{}", accel.empty() ? "" : ",", name, exact(s.a[k]), rot ? "rad/s^2" : "m/s^2");
    vel += fmt::format("{}{}={}{}", vel.empty() ? "" : ",", name, exact(s.v[k]), rot ? "rad/s" : "m/s");
  }
  return fmt::format("--at {} --accel {} --vel {} --payload {}", at, accel, vel, s.payload ? "on" : "off");
}

std::string format_envelope(const Model& model, const Envelope& envelope, Format format) {
  switch (format) {
    case Format::json:
      return envelope_json(model, envelope).dump(2) + "\n";
    case Format::csv:
      return envelope_csv(model, envelope);
    case Format::table:
      return envelope_table(model, envelope);
  }
  return {};
}

}  // namespace gantry
