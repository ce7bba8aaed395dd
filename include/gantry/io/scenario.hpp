// Scenario files (TOML) compiled to a Model: the general form ([[axis]], [[body]], [[force]])
// and the paper's own form ([scheme] with the letters a..w). See docs/input-format.md.
#pragma once

#include <string>
#include <string_view>

#include "gantry/model/model.hpp"

namespace gantry {

// Largest scenario file accepted, a guard against feeding the tool a wrong file.
constexpr size_t kMaxScenarioBytes = 4 * 1024 * 1024;

// Compiles TOML text; `file` names it in error messages. Throws InputError on every mistake.
Model compile_scenario(std::string_view text, const std::string& file);

// Reads and compiles a file (must exist, be UTF-8 text, not empty, at most kMaxScenarioBytes).
Model load_scenario_file(const std::string& path);

// The embedded GUDEL FP 4 reference (data/fp4.toml, in the [scheme] form).
std::string_view embedded_fp4_toml();
Model load_reference();
inline constexpr const char* kReferenceFile = "fp4.toml";

}  // namespace gantry
