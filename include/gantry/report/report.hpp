// The report a designer hands on (paper steps 1 and 10-11): one self-contained HTML page with the
// input data, the scheme views, the reduced loads of both methods side by side, the roller and
// drive loads, the envelope with charts of each quantity's extremes, the cycle's plots, the sizing
// verdicts and the formulas used with their paper sections. No script and no network: it opens and
// prints anywhere; page breaks never cut a table.
#pragma once

#include <string>
#include <vector>

#include "gantry/model/model.hpp"
#include "gantry/sizing/catalog_set.hpp"

namespace gantry {

struct ReportOptions {
  double rate_Hz = 200;                     // sampling of the cycle's plots and history
  std::vector<std::string> input_warnings;  // of reading the scenario (Diagnostics), listed first
  bool part_masses = true;                  // the parts' masses fed back (gantry size --part-masses)
  int payload_map = 0;                      // n > 1: a performance section with the payload capacity over an n x n grid
  double payload_offset = 0.1;              // [m]: of the payload's centre of mass in X and Y, the grid's half width
};

// Computes everything (loads in the paper's sense case, envelope, cycle or the full-stroke default,
// sizing against `catalogs`) and returns the page. Warnings of the computations are listed in it.
std::string report_html(const Model& model, const CatalogSet& catalogs, const ReportOptions& options = {});

}  // namespace gantry
