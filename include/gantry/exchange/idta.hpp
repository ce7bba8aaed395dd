// The load cycle of each axis as the submodel PowerDriveTrainSizing of IDTA 02021-1-0 "Sizing of
// Power Drive Trains" (version 1.0; element names and semantic IDs as its template, revision 1.0.1,
// gives them), in the AAS JSON serialisation, with its motion file: the CSV the submodel's
// MotionSectionFile names, one row a sample of the cycle (time, position, velocity, acceleration,
// the force or torque the drive applies at the load). For handing the load cycle to a drive
// maker's sizing tool. docs/robot-descriptions.md.
#pragma once

#include <string>
#include <vector>

#include "gantry/model/model.hpp"

namespace gantry {

// The submodel's semantic ID (IDTA 02021-1-0)
inline constexpr const char* kIdtaSizingSemanticId = "https://admin-shell.io/idta/PowerDriveTrainSizing/1/0";

struct IdtaOptions {
  double rate_Hz = 1000;              // the cycle's sampling rate
  std::string scenario_file;          // the SizingProjectLink (the scenario as given; "fp4.toml" for the embedded one)
  std::string date_time;              // DateCreated and DateChanged, xs:dateTime ("2026-12-22T08:00:00Z")
  std::string tool = "gantry-loads";  // SizingToolName, with its version
};

struct IdtaAxisFiles {
  std::string axis;
  std::string json_name, json;  // the file name (no directory) and its text
  std::string csv_name, csv;
};

struct IdtaExport {
  std::vector<IdtaAxisFiles> axes;  // one pair a axis, in chain order
  bool default_cycle = false;       // the scenario has no [cycle]: the full-stroke cycle was sampled
  // what the submodels leave out of the scenario: a [duty] that the template's UsageProfile (whole
  // cycles a minute, hours a day, days a year) cannot hold
  std::vector<std::string> notes;
};

// Samples the scenario's cycle (or the full-stroke cycle, full_stroke_cycle) at rate_Hz and writes
// a submodel and motion file per axis; a [duty] with cycles_per_hour, hours_per_day and
// days_per_year in whole cycles a minute, hours and days becomes the UsageProfile. The files' names are the axis' name
// ("X.json", "X_motion.csv"), with characters other than letters, digits, '.', '-' and '_' as '_'.
IdtaExport idta_export(const Model& model, const IdtaOptions& options);

}  // namespace gantry
