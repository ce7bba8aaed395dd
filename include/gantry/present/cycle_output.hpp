// Presentation of a cycle's load history: the history itself (CSV or JSON, SI units) and its
// summary (cycle time, and per quantity the peak, RMS and cubic mean with units).
#pragma once

#include <string>

#include "gantry/motion/cycle.hpp"
#include "gantry/present/output.hpp"

namespace gantry {

// CSV: one row per sample, columns t_s, per axis position, velocity, acceleration, payload, then
// every quantity. JSON: the same columns as arrays under "history", with "summary".
std::string format_history(const Model& model, const CyclePlan& plan, const LoadHistory& history, double rate_Hz,
                           Format format);

// A readable table of the summary.
std::string format_cycle_summary(const Model& model, const CyclePlan& plan, const LoadHistory& history);

}  // namespace gantry
