// Presentation of one evaluation: readable tables with units, JSON (SI units, stable keys), CSV.
#pragma once

#include <string>
#include <vector>

#include "gantry/loads/data.hpp"
#include "gantry/loads/paper_input.hpp"
#include "gantry/model/state.hpp"

namespace gantry {

enum class Format { table, json, csv };

// the corrected method's results
std::string format_loads(const Model& model, const State& state, const Data& data, Format format,
                         const std::vector<std::string>& warnings);

// the paper method's results
std::string format_paper(const Model& model, const State& state, const PaperSetup& setup, const PaperResult& result,
                         Format format, const std::vector<std::string>& warnings);

// Writes text to path through a temporary file renamed into place, so that a failed run never
// leaves a partial file. Throws std::runtime_error when it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace gantry
