// The IDTA 02021 export of the FP 4: each axis' submodel holds every element its template marks
// mandatory (cardinality One or OneToMany, under the template's idShorts and semantic IDs), and its
// motion file holds the cycle as the template defines the file, each row's drive force equal to an
// evaluation of the loads at the row's state.
#include "gantry/exchange/idta.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gantry/io/scenario.hpp"
#include "gantry/loads/data.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/motion/cycle.hpp"

namespace gantry {
namespace {

using nlohmann::json;

const std::string kIdta = "https://admin-shell.io/idta/PowerDriveTrainSizing/";

IdtaOptions options() {
  IdtaOptions o;
  o.rate_Hz = 50;
  o.scenario_file = "fp4.toml";
  o.date_time = "2026-12-22T08:00:00Z";
  o.tool = "gantry-loads test";
  return o;
}

// the element of that idShort among `elements`, checked to be of that model type and semantic ID
const json& element(const json& elements, const std::string& id_short, const std::string& model_type,
                    const std::string& semantic_id) {
  static const json none;
  for (const json& e : elements)
    if (e.at("idShort") == id_short) {
      EXPECT_EQ(e.at("modelType"), model_type) << id_short;
      EXPECT_EQ(e.at("semanticId").at("keys").at(0).at("value"), semantic_id) << id_short;
      EXPECT_EQ(e.at("semanticId").at("keys").at(0).at("type"), "GlobalReference") << id_short;
      return e;
    }
  ADD_FAILURE() << "no element " << id_short << " in " << elements.dump().substr(0, 300);
  return none;
}

std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ';');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// IDTA 02021-1-0, template 1.0.1: the mandatory elements of the submodel, and those of the motion
// section of a linear or rotary axis
TEST(Idta, EveryAxisSubmodelHoldsTheTemplatesMandatoryElements) {
  const Model model = load_reference();
  const IdtaExport out = idta_export(model, options());
  ASSERT_EQ(out.axes.size(), 4u);
  EXPECT_FALSE(out.default_cycle);
  for (const IdtaAxisFiles& f : out.axes) {
    SCOPED_TRACE(f.axis);
    const bool rotary = f.axis == "C";
    EXPECT_EQ(f.json_name, f.axis + ".json");
    EXPECT_EQ(f.csv_name, f.axis + "_motion.csv");
    const json j = json::parse(f.json);
    ASSERT_EQ(j.at("submodels").size(), 1u);
    const json& sm = j.at("submodels").at(0);
    EXPECT_EQ(sm.at("idShort"), "PowerDriveTrainSizing");
    EXPECT_EQ(sm.at("modelType"), "Submodel");
    EXPECT_EQ(sm.at("kind"), "Instance");
    EXPECT_EQ(sm.at("semanticId").at("keys").at(0).at("value"), kIdtaSizingSemanticId);
    EXPECT_EQ(sm.at("id"), "urn:gantry-loads:PowerDriveTrainSizing:GUDEL_FP_4_reference__assumed_data_:" + f.axis);
    const json& elements = sm.at("submodelElements");
    const json& project = element(elements, "SizingProjectInformation", "SubmodelElementCollection",
                                  kIdta + "SizingProjectInformation1/0");
    const json& p = project.at("value");
    element(p, "ClientName", "Property", kIdta + "ClientName/1/0");
    EXPECT_EQ(element(p, "SizingProjectName", "Property", kIdta + "SizingProjectName/1/0").at("value"), model.name);
    EXPECT_EQ(
        element(p, "SizingProjectAxisReference", "Property", kIdta + "SizingProjectAxisReference/1/0").at("value"),
        f.axis);
    EXPECT_EQ(element(p, "SizingProjectLink", "File", kIdta + "SizingProjectLink/1/0").at("value"), "fp4.toml");
    EXPECT_EQ(element(p, "SizingToolName", "Property", kIdta + "SizingToolName/1/0").at("value"), "gantry-loads test");
    const json& created = element(p, "DateCreated", "Property", kIdta + "DateCreated/1/0");
    EXPECT_EQ(created.at("valueType"), "xs:dateTime");
    EXPECT_EQ(created.at("value"), "2026-12-22T08:00:00Z");
    element(p, "DateChanged", "Property", kIdta + "DateChanged/1/0");
    element(p, "ContactInformation", "SubmodelElementCollection",
            "https://admin-shell.io/zvei/nameplate/1/0/ContactInformations/ContactInformation");
    const json& req = element(elements, "ApplicationRequirements", "SubmodelElementCollection",
                              kIdta + "ApplicationRequirements/1/0");
    const json& pattern =
        element(req.at("value"), "MotionPattern", "SubmodelElementCollection", kIdta + "MotionPattern/1/0");
    EXPECT_EQ(
        element(pattern.at("value"), "MotionPatternName", "Property", kIdta + "MotionPatternName/1/0").at("value"),
        "cycle");
    const json& sections = element(pattern.at("value"), "MotionPatternSections", "SubmodelElementCollection",
                                   kIdta + "MotionPatternSections/1/0");
    const json& section = rotary ? element(sections.at("value"), "RotativeSection", "SubmodelElementCollection",
                                           kIdta + "RotativeMotionPatternSection/1/0")
                                 : element(sections.at("value"), "LinearSection", "SubmodelElementCollection",
                                           kIdta + "LinearMotionPatternSection/1/0");
    const std::string meta_name = rotary ? "MetadataRotativeMotionFile" : "MetadataLinearMotionFile";
    const json& meta = element(section.at("value"), meta_name, "SubmodelElementCollection", kIdta + meta_name + "/1/0");
    const std::vector<std::string> mandatory =
        rotary ? std::vector<std::string>{"AngularPosition", "AngularVelocity", "AngularAcceleration"}
               : std::vector<std::string>{"Position", "LinearVelocity", "LinearAcceleration"};
    element(meta.at("value"), "Time", "Property", "https://admin-shell.io/idta/TimeSeries/RelativePointInTime/1/1");
    for (const std::string& m : mandatory) element(meta.at("value"), m, "Property", kIdta + m + "/1/0");
    element(meta.at("value"), rotary ? "LoadTorque" : "LoadSideForce", "Property",
            kIdta + (rotary ? "LoadTorque" : "LoadSideForce") + "/1/0");
    const json& motion_file =
        element(section.at("value"), "MotionSectionFile", "File", kIdta + "MotionSectionFile/1/0");
    EXPECT_EQ(motion_file.at("value"), f.csv_name);
    EXPECT_EQ(motion_file.at("contentType"), "text/csv");
    // the file's columns are the metadata record's, in its order
    const std::vector<std::vector<std::string>> rows = rows_of(f.csv);
    ASSERT_GE(rows.size(), 2u);
    ASSERT_EQ(rows[0].size(), meta.at("value").size());
    for (size_t c = 0; c < rows[0].size(); ++c)
      EXPECT_EQ(rows[0][c].substr(0, rows[0][c].find(" [")), meta.at("value").at(c).at("idShort"));
  }
  EXPECT_EQ(rows_of(out.axes[0].csv)[0],
            (std::vector<std::string>{"Time [s]", "Position [m]", "LinearVelocity [m/s]", "LinearAcceleration [m/s^2]",
                                      "LoadSideForce [N]", "FrictionForce [N]"}));
  EXPECT_EQ(rows_of(out.axes[3].csv)[0],
            (std::vector<std::string>{"Time [s]", "AngularPosition [rad]", "AngularVelocity [rad/s]",
                                      "AngularAcceleration [rad/s^2]", "LoadTorque [N*m]"}));
}

// each row is the cycle's state at its time, and its drive force the loads' at that state
TEST(Idta, MotionFileRowsAreTheCyclesStatesAndDriveForces) {
  const Model model = load_reference();
  const IdtaExport out = idta_export(model, options());
  const CyclePlan plan = plan_cycle(model);
  State state = State::rest(model);
  Data data(model);
  for (size_t k = 0; k < out.axes.size(); ++k) {
    const std::vector<std::vector<std::string>> rows = rows_of(out.axes[k].csv);
    EXPECT_GE(rows.size(), 1 + plan.duration * 50) << out.axes[k].axis;  // a sample every 1/50 s, and the end
    EXPECT_EQ(std::strtod(rows.back()[0].c_str(), nullptr), plan.duration);
    for (size_t i = 1; i < rows.size(); ++i) {
      const double t = std::strtod(rows[i][0].c_str(), nullptr);
      cycle_state_at(model, plan, t, state);
      evaluate_loads(model, state, data);
      EXPECT_NEAR(std::strtod(rows[i][1].c_str(), nullptr), state.q[k], 1e-12);
      EXPECT_NEAR(std::strtod(rows[i][2].c_str(), nullptr), state.v[k], 1e-12);
      EXPECT_NEAR(std::strtod(rows[i][3].c_str(), nullptr), state.a[k], 1e-12);
      EXPECT_NEAR(std::strtod(rows[i][4].c_str(), nullptr), data.axis[k].drive,
                  1e-9 * (1 + std::abs(data.axis[k].drive)));
      if (k < 3) EXPECT_NEAR(std::strtod(rows[i][5].c_str(), nullptr), data.axis[k].friction_N, 1e-9 * 1e4);
      for (const std::string& cell : rows[i]) EXPECT_EQ(cell.find(','), std::string::npos);
    }
  }
}

TEST(Idta, WithoutACycleTheFullStrokeCycle) {
  const std::string text = R"(
name = "slide"
[[axis]]
name = "Z/1"
direction = [0, 0, 1]
range = ["0 mm", "500 mm"]
v_max = "1 m/s"
a_max = "2 m/s^2"
[[body]]
name = "b"
axis = "Z/1"
mass = "10 kg"
com = ["0 mm", "0 mm", "0 mm"]
)";
  const IdtaExport out = idta_export(compile_scenario(text, "slide.toml"), options());
  EXPECT_TRUE(out.default_cycle);
  ASSERT_EQ(out.axes.size(), 1u);
  EXPECT_EQ(out.axes[0].json_name, "Z_1.json");
  EXPECT_NE(out.axes[0].json.find("\"full-stroke cycle\""), std::string::npos);
  // at rest at the start: the drive holds the weight
  const std::vector<std::string> first = rows_of(out.axes[0].csv)[1];
  ASSERT_EQ(first.size(), 6u);
  EXPECT_EQ(first[0], "0");
  EXPECT_EQ(first[3], "0");
  EXPECT_NEAR(std::strtod(first[4].c_str(), nullptr), 10 * 9.81, 1e-12);
}

// a [duty] in whole cycles a minute, hours a day and days a year is the UsageProfile; another is noted
TEST(Idta, DutyAsTheUsageProfile) {
  Model model = load_reference();
  model.duty = Duty{};
  model.duty->cycles_per_hour = 120;
  model.duty->hours_per_day = 16;
  model.duty->days_per_year = 250;
  IdtaExport out = idta_export(model, options());
  EXPECT_TRUE(out.notes.empty());
  const json req = json::parse(out.axes[0].json).at("submodels").at(0).at("submodelElements").at(1);
  const json& usage = element(req.at("value"), "UsageProfile", "SubmodelElementCollection", kIdta + "UsageProfile/1/0");
  EXPECT_EQ(element(usage.at("value"), "CyclesPerMinute", "Property", kIdta + "CyclesPerMinute/1/0").at("value"), "2");
  EXPECT_EQ(
      element(usage.at("value"), "OperatingHoursPerDay", "Property", kIdta + "OperatingHoursPerDay/1/0").at("value"),
      "16");
  EXPECT_EQ(
      element(usage.at("value"), "OperatingDaysPerYear", "Property", kIdta + "OperatingDaysPerYear/1/0").at("value"),
      "250");
  model.duty->cycles_per_hour = 90;
  out = idta_export(model, options());
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_EQ(out.notes[0],
            "the [duty] (90 cycles an hour, 16 hours a day, 250 days a year) is not in the submodels: their "
            "UsageProfile takes whole cycles a minute, hours a day and days a year, all three");
  EXPECT_EQ(out.axes[0].json.find("UsageProfile"), std::string::npos);
}

}  // namespace
}  // namespace gantry
