// The engine for the page (web/index.html): the commands of apps/gantry on a scenario's text,
// through embind. run(command, text, file, options) returns JSON: {"ok": true, "output": what the
// command prints, "warnings": [...]} or {"ok": false, "error": {"file", "line", "column",
// "message": the command's message}}. The scenario compiled last is kept, so that moving a slider
// evaluates without reading the text again.
#include <emscripten/bind.h>

#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "gantry/draw/scheme.hpp"
#include "gantry/gantry.hpp"
#include "gantry/report/report.hpp"

namespace gantry {
namespace {

using json = nlohmann::json;

struct Compiled {
  std::string text, file;
  Model model;
  std::vector<std::string> warnings;
};

const Compiled& compiled(const std::string& text, const std::string& file) {
  static std::optional<Compiled> last;
  if (!last || last->text != text || last->file != file) {
    last.reset();
    Diagnostics diag;
    Model model = compile_scenario(text, file, diag);
    last = Compiled{text, file, std::move(model), diag.warnings};
  }
  return *last;
}

std::string option(const json& o, const char* key, const std::string& otherwise = "") {
  return o.contains(key) && o[key].is_string() ? o[key].get<std::string>() : otherwise;
}

StateOptions state_options(const json& o) {
  StateOptions s;
  s.at = option(o, "at");
  s.accel = option(o, "accel");
  s.vel = option(o, "vel");
  s.allow_outside_range = o.value("allow_outside_range", false);
  return s;
}

// the time of one corrected evaluation of the scenario [ms], over 64 states spread over the
// axes' ranges with every axis at its acceleration limit in either sense (never the same state
// twice in a row, so that no warm start of the rollers' solution is reused unchanged)
double evaluation_ms(const Model& model) {
  Data data(model);
  std::vector<State> states(64, State::rest(model));
  for (size_t i = 0; i < states.size(); ++i)
    for (int k = 0; k < model.n_axes(); ++k) {
      const Axis& axis = model.axes[k];
      const double share = static_cast<double>((i * 37 + static_cast<size_t>(k) * 11) % 64) / 63;
      states[i].q[k] = axis.range_min + share * (axis.range_max - axis.range_min);
      states[i].a[k] = ((i >> k) & 1) ? axis.a_max : -axis.d_max;
    }
  // the best of three batches: the page's clock is coarse (0.1 ms in Chromium), and the machine
  // may be busy with other work
  constexpr int kRuns = 8192;
  double best = std::numeric_limits<double>::infinity();
  for (int batch = 0; batch < 3; ++batch) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kRuns; ++i) evaluate_loads(model, states[static_cast<size_t>(i) % states.size()], data);
    const std::chrono::duration<double, std::milli> dt = std::chrono::steady_clock::now() - t0;
    best = std::min(best, dt.count() / kRuns);
  }
  return best;
}

json run_command(const std::string& command, const std::string& text, const std::string& file, const json& o) {
  const Compiled& c = compiled(text, file);
  json out = {{"ok", true}};
  std::vector<std::string> warnings = c.warnings;
  if (command == "loads") {
    LoadsOptions lo;
    lo.format = "json";
    lo.method = option(o, "method", "corrected");
    lo.payload = option(o, "payload", "on");
    lo.state = state_options(o);
    const CommandText r = loads_text(c.model, warnings, lo);
    out["output"] = r.text, warnings = r.warnings;
  } else if (command == "scheme") {
    SchemeCliOptions so;
    so.view = option(o, "view", "front");
    so.payload = option(o, "payload", "on");
    so.state = state_options(o);
    const SchemeDrawing d = scheme_drawing(c.model, warnings, so);
    out["output"] = render_svg(d.scene), warnings = d.warnings;
  } else if (command == "envelope") {
    const Envelope env = compute_envelope(c.model);
    // the members' worst deflections and frequencies, as gantry envelope gives them
    const std::optional<WorstDeflection> structure =
        has_structure(c.model) ? std::optional<WorstDeflection>(worst_deflection(c.model)) : std::nullopt;
    out["output"] = format_envelope(c.model, env, Format::json, file, structure ? &*structure : nullptr);
    add_warnings(warnings, env.warnings);
  } else if (command == "cycle") {
    const Model model = at_bounds(c.model, "", warnings, "gantry cycle");
    if (!model.cycle)
      throw InputError({model.source_file, 0, 0},
                       "no [cycle] in the scenario, expected a [cycle] table with [[cycle.move]] entries");
    const double rate = parse_rate(option(o, "rate", "100 Hz"), "gantry cycle");
    const CyclePlan plan = plan_cycle(model);
    const LoadHistory history = compute_load_history(model, plan, rate);
    // the motors' speed, torque, current and power where the drive train is named, as gantry cycle
    std::vector<MotorCycle> motors;
    add_warnings(warnings, history.warnings);
    if (names_components(model)) {
      const CatalogSet catalogs = catalogs_for("");
      add_warnings(warnings, drive_limit_warnings(model, catalogs, history));
      motors = motor_cycle(model, catalogs, history);
    }
    out["output"] = format_history(model, plan, history, rate, Format::json, motors);
    out["summary"] = format_cycle_summary(model, plan, history, Format::json, motors);
  } else if (command == "size") {
    SizeCliOptions zo;
    zo.format = "json";
    zo.bom = "bom.csv";  // asks for the bill of materials; nothing is written
    zo.rate = option(o, "rate", "1 kHz");
    const SizeText r = size_text(c.model, warnings, zo);
    out["output"] = r.text, out["bom"] = r.bom, out["pass"] = r.pass, warnings = r.warnings;
  } else if (command == "report") {
    ReportOptions ro;
    ro.input_warnings = counted_once(c.warnings);
    out["output"] = report_html(c.model, catalogs_for(""), ro);
  } else if (command == "axes") {
    // what the page's sliders need: each axis' range from the reference pose, in SI units, and the
    // scheme's views
    json axes = json::array();
    for (const Axis& a : c.model.axes)
      axes.push_back({{"name", a.name},
                      {"rotary", a.kind != AxisKind::linear},
                      {"range", {a.range_min, a.range_max}},
                      {"range_text", range_text(a)}});
    out["output"] = axes.dump();
    out["views"] = scheme_views(c.model);
  } else if (command == "time") {
    out["evaluation_ms"] = evaluation_ms(c.model);
  } else {
    throw std::invalid_argument("unknown command '" + command + "'");
  }
  out["warnings"] = counted_once(warnings);
  return out;
}

std::string run(const std::string& command, const std::string& text, const std::string& file,
                const std::string& options) {
  try {
    return run_command(command, text, file, options.empty() ? json::object() : json::parse(options)).dump();
  } catch (const InputError& e) {
    const SourcePosition& p = e.position();
    return json{
        {"ok", false},
        {"error",
         {{"file", p.file}, {"line", p.line}, {"column", p.column}, {"message", e.what()}, {"detail", e.detail()}}}}
        .dump();
  } catch (const std::exception& e) {
    return json{{"ok", false}, {"error", {{"message", std::string("gantry: error: ") + e.what()}}}}.dump();
  }
}

std::string example() { return std::string(embedded_fp4_toml()); }

}  // namespace
}  // namespace gantry

EMSCRIPTEN_BINDINGS(gantry) {
  emscripten::function("run", &gantry::run);
  emscripten::function("example", &gantry::example);
}
