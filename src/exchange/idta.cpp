#include "gantry/exchange/idta.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "gantry/loads/quantities.hpp"
#include "gantry/motion/cycle.hpp"
#include "gantry/sizing/size_robot.hpp"

namespace gantry {
namespace {

using nlohmann::json;

// the semantic IDs of the template's elements used here, as IDTA 02021-1-0's template spells them
constexpr const char* kBase = "https://admin-shell.io/idta/PowerDriveTrainSizing/";

json semantic(const std::string& id) {
  return {{"type", "ExternalReference"}, {"keys", json::array({{{"type", "GlobalReference"}, {"value", id}}})}};
}
std::string idta(const std::string& name) { return kBase + name + "/1/0"; }

json property(const std::string& id_short, const std::string& semantic_id, const char* value_type,
              const std::string* value = nullptr) {
  json p = {{"idShort", id_short},
            {"semanticId", semantic(semantic_id)},
            {"valueType", value_type},
            {"modelType", "Property"}};
  if (value) p["value"] = *value;
  return p;
}

json file(const std::string& id_short, const std::string& semantic_id, const char* content_type,
          const std::string& value) {
  return {{"idShort", id_short},
          {"semanticId", semantic(semantic_id)},
          {"contentType", content_type},
          {"value", value},
          {"modelType", "File"}};
}

// an empty collection has no value (the AAS schema allows no empty list)
json collection(const std::string& id_short, const std::string& semantic_id, json elements) {
  json c = {{"idShort", id_short}, {"semanticId", semantic(semantic_id)}, {"modelType", "SubmodelElementCollection"}};
  if (!elements.empty()) c["value"] = std::move(elements);
  return c;
}

// letters, digits, '.', '-' and '_' as they are, anything else '_'
std::string file_stem(const std::string& name) {
  std::string out;
  for (const char c : name)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out.empty() ? "axis" : out;
}

// the columns of the motion file, as the template's metadata record names them, with units
struct Column {
  const char* id_short;
  const char* semantic_id;  // full
  const char* unit;
};

std::vector<Column> columns(bool rotary) {
  const char* time = "https://admin-shell.io/idta/TimeSeries/RelativePointInTime/1/1";
  if (rotary)
    return {{"Time", time, "s"},
            {"AngularPosition", "AngularPosition", "rad"},
            {"AngularVelocity", "AngularVelocity", "rad/s"},
            {"AngularAcceleration", "AngularAcceleration", "rad/s^2"},
            {"LoadTorque", "LoadTorque", "N*m"}};
  return {{"Time", time, "s"},
          {"Position", "Position", "m"},
          {"LinearVelocity", "LinearVelocity", "m/s"},
          {"LinearAcceleration", "LinearAcceleration", "m/s^2"},
          {"LoadSideForce", "LoadSideForce", "N"},
          {"FrictionForce", "FrictionForce", "N"}};
}

std::string column_semantic(const Column& c) {
  const std::string s = c.semantic_id;
  return s.rfind("https://", 0) == 0 ? s : idta(s);
}

// the [duty] as the template's UsageProfile, whose three values are whole numbers; null where the
// scenario gives none or one that is not whole (with a note)
json usage_profile(const Model& model, std::vector<std::string>& notes) {
  if (!model.duty) return nullptr;
  const Duty& d = *model.duty;
  const double per_minute = d.cycles_per_hour / 60;
  const auto whole = [](double x) { return x > 0 && x == std::floor(x); };
  if (!whole(per_minute) || !whole(d.hours_per_day) || !whole(d.days_per_year)) {
    notes.push_back(fmt::format(
        "the [duty] ({:g} cycles an hour, {:g} hours a day, {:g} days a year) is not in the submodels: their "
        "UsageProfile takes whole cycles a minute, hours a day and days a year, all three",
        d.cycles_per_hour, d.hours_per_day, d.days_per_year));
    return nullptr;
  }
  const std::string cpm = fmt::format("{}", static_cast<long long>(per_minute));
  const std::string hpd = fmt::format("{}", static_cast<long long>(d.hours_per_day));
  const std::string dpy = fmt::format("{}", static_cast<long long>(d.days_per_year));
  return collection("UsageProfile", idta("UsageProfile"),
                    json::array({property("CyclesPerMinute", idta("CyclesPerMinute"), "xs:integer", &cpm),
                                 property("OperatingHoursPerDay", idta("OperatingHoursPerDay"), "xs:long", &hpd),
                                 property("OperatingDaysPerYear", idta("OperatingDaysPerYear"), "xs:long", &dpy)}));
}

}  // namespace

IdtaExport idta_export(const Model& model, const IdtaOptions& o) {
  IdtaExport out;
  const json usage = usage_profile(model, out.notes);
  out.default_cycle = !model.cycle;
  const Cycle cycle = model.cycle ? *model.cycle : full_stroke_cycle(model);
  const CyclePlan plan = plan_cycle(model, cycle);
  const LoadHistory h = compute_load_history(model, plan, o.rate_Hz);
  const int n = model.n_axes();
  std::set<std::string> stems;
  for (int k = 0; k < n; ++k) {
    const Axis& axis = model.axes[k];
    const bool rotary = axis.kind == AxisKind::rotary;
    IdtaAxisFiles f;
    f.axis = axis.name;
    std::string stem = file_stem(axis.name);
    if (!stems.insert(stem).second) stem += fmt::format("_{}", k + 1);
    f.json_name = stem + ".json";
    f.csv_name = stem + "_motion.csv";

    // the motion file: a heading "idShort [unit]", ';' between columns, '.' as decimal separator
    const std::vector<Column> cols = columns(rotary);
    for (size_t c = 0; c < cols.size(); ++c)
      f.csv += fmt::format("{}{} [{}]", c ? ";" : "", cols[c].id_short, cols[c].unit);
    f.csv += "\n";
    const int drive = find_quantity(h.quantities, QuantityKind::drive, k);
    const size_t nq = h.quantities.size();
    for (size_t i = 0; i < h.t.size(); ++i) {
      const size_t s = i * static_cast<size_t>(n) + static_cast<size_t>(k);
      f.csv +=
          fmt::format("{};{};{};{};{}", h.t[i], h.q[s], h.v[s], h.a[s], h.values[i * nq + static_cast<size_t>(drive)]);
      if (!rotary) f.csv += fmt::format(";{}", h.friction[s]);
      f.csv += "\n";
    }

    // the submodel: the template's mandatory elements, and the motion pattern of this axis
    json metadata = json::array();
    // the columns as the template declares them (xs:long, no value: the values are the file's)
    for (const Column& c : cols) metadata.push_back(property(c.id_short, column_semantic(c), "xs:long"));
    const char* section = rotary ? "RotativeSection" : "LinearSection";
    const json motion_section = collection(
        section, idta(rotary ? "RotativeMotionPatternSection" : "LinearMotionPatternSection"),
        json::array({collection(rotary ? "MetadataRotativeMotionFile" : "MetadataLinearMotionFile",
                                idta(rotary ? "MetadataRotativeMotionFile" : "MetadataLinearMotionFile"), metadata),
                     file("MotionSectionFile", idta("MotionSectionFile"), "text/csv", f.csv_name)}));
    const std::string pattern_name = out.default_cycle ? "full-stroke cycle" : "cycle";
    const std::string tool = o.tool;
    const json project = collection(
        "SizingProjectInformation", kBase + std::string("SizingProjectInformation1/0"),
        json::array(
            {property("ClientName", idta("ClientName"), "xs:string"),
             property("SizingProjectName", idta("SizingProjectName"), "xs:string", &model.name),
             property("SizingProjectAxisReference", idta("SizingProjectAxisReference"), "xs:string", &axis.name),
             file("SizingProjectLink", idta("SizingProjectLink"), "application/toml", o.scenario_file),
             property("SizingToolName", idta("SizingToolName"), "xs:string", &tool),
             property("DateCreated", idta("DateCreated"), "xs:dateTime", &o.date_time),
             property("DateChanged", idta("DateChanged"), "xs:dateTime", &o.date_time),
             collection("ContactInformation",
                        "https://admin-shell.io/zvei/nameplate/1/0/ContactInformations/ContactInformation",
                        json::array())}));
    json requirements = collection(
        "ApplicationRequirements", idta("ApplicationRequirements"),
        json::array({collection(
            "MotionPattern", idta("MotionPattern"),
            json::array({property("MotionPatternName", idta("MotionPatternName"), "xs:string", &pattern_name),
                         collection("MotionPatternSections", idta("MotionPatternSections"),
                                    json::array({motion_section}))}))}));
    if (!usage.is_null()) requirements["value"].push_back(usage);
    std::string id;
    for (const char c : model.name + ":" + axis.name)
      id += std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '-' || c == '.' ? c : '_';
    const json submodel = {{"idShort", "PowerDriveTrainSizing"},
                           {"id", "urn:gantry-loads:PowerDriveTrainSizing:" + id},
                           {"kind", "Instance"},
                           {"administration", {{"version", "1"}, {"revision", "0"}}},
                           {"semanticId", semantic(kIdtaSizingSemanticId)},
                           {"submodelElements", json::array({project, requirements})},
                           {"modelType", "Submodel"}};
    f.json = json{{"submodels", json::array({submodel})}}.dump(2) + "\n";
    out.axes.push_back(std::move(f));
  }
  return out;
}

}  // namespace gantry
