// A robot description in URDF (read by urdfdom) as a scenario: its prismatic and revolute joints
// become axes, its links' inertials bodies, in the frame of the URDF's root link at the pose where
// every joint is at 0 (the reference pose). What URDF does not carry (rollers, drives, calculus
// centres, accelerations) becomes placeholders of the written scenario; what cannot be mapped
// (continuous, floating, planar and mimic joints, closed chains, masses on the base) becomes a
// note. docs/robot-descriptions.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gantry/model/model.hpp"

namespace gantry {

// Largest URDF file accepted, as for scenarios.
constexpr size_t kMaxUrdfBytes = 4 * 1024 * 1024;

// One URDF joint mapped to an axis: the axis (name, kind, direction, origin, range and v_max; the
// centre at the joint's origin) and what the scenario writes beside it.
struct ImportedAxis {
  Axis axis;
  std::string joint_type;     // "prismatic" or "revolute"
  bool has_velocity = false;  // the URDF gives a velocity limit > 0 (else v_max is a placeholder)
  double effort = 0;          // the URDF's effort limit [N or N*m], 0 where none
  SourcePosition source;      // the <joint> element
};

// The links that move with one axis (or rest on the base, axis -1), one body each: a link and the
// links fixed to it (fixed joints, and the joints that could not be mapped) share an axis.
struct ImportedBody {
  Body body;              // world frame at the reference pose; `axis` its axis index
  std::string joint;      // the joint that fixes its link to the axis' link ("" for the axis' own)
  SourcePosition source;  // the <link> element
};

struct UrdfImport {
  std::string robot_name;            // <robot name>
  std::string file;                  // as given to import_urdf
  std::string root_link;             // the link whose frame is the world
  std::vector<ImportedAxis> axes;    // the chain, base outwards
  std::vector<ImportedBody> bodies;  // links with a mass, on an axis, in the URDF's order
  // what could not be mapped, each "file:line:col: note: ..." where the position is known
  std::vector<std::string> notes;
};

// Reads a URDF; `file` names it in messages. Throws InputError, at the element where it is known
// (file:line:col), else at the file: for XML that does not parse, a URDF that urdfdom rejects, a
// chain that is not serial, more than 6 axes or none, a negative mass, an inertia no body has, a
// zero joint axis, a range with lower > upper.
UrdfImport import_urdf(std::string_view xml, const std::string& file);
UrdfImport import_urdf_file(const std::string& path);

// The scenario of an import in the general form: the axes and bodies with their values, and, marked
// "# fill in", what the URDF does not carry: valid defaults (t_acc, centre_at at the joint's
// origin, v_max where the URDF gives none) and commented-out tables (rollers, drive, payload).
// It loads as it is; its loads are the bodies' alone until the placeholders are filled in.
std::string urdf_scenario_toml(const UrdfImport& imported);

// The model the written scenario describes, at full precision: the axes with the placeholders'
// values (no rollers, no drive layout, the centre at the joint's origin), the bodies, gravity 9.81
// m/s^2 along -Z.
Model model_of(const UrdfImport& imported);

// The placeholder default of every axis' t_acc [s] (its accelerations v_max / t_acc).
constexpr double kPlaceholderTacc = 0.5;

}  // namespace gantry
