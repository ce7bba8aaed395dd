// Many states evaluated in one call, a row of quantities (load_quantities' order) per state: the
// path of load histories, parametric sweeps and the bindings. Where it pays off here
// (evaluate_x4_pays_off) four states go through one evaluation on four-wide vectors; the results
// agree with evaluate_loads' at each state to rounding, and its warm start passes from state to
// state, as consecutive evaluations' would.
#pragma once

#include <memory>
#include <vector>

#include "gantry/loads/quantities.hpp"
#include "gantry/model/model.hpp"

namespace gantry {

// States laid out row by row, as a LoadHistory holds them: q, v, a [state * n_axes + axis], the
// payload flag per state (nullptr: every state with the payload on). Read only.
struct StateRows {
  size_t count = 0;
  const double* q = nullptr;
  const double* v = nullptr;
  const double* a = nullptr;
  const char* payload = nullptr;
};

// What evaluate_rows gives besides the rows, over all the states of the call.
struct RowStats {
  std::vector<double> least;    // per quantity, its least value (+inf for no state)
  std::vector<double> highest;  // per quantity, the greatest of 0 and its values
  std::vector<long> tip_state;  // per axis, the first state at which its rollers cannot hold the
                                // load (the member tips), -1: none
};

// The buffers of evaluate_rows for one model, kept between calls. One per thread.
class BatchWorkspace {
 public:
  explicit BatchWorkspace(const Model& model);
  ~BatchWorkspace();
  BatchWorkspace(const BatchWorkspace&) = delete;
  BatchWorkspace& operator=(const BatchWorkspace&) = delete;
  const std::vector<LoadQuantity>& quantities() const;
  struct Impl;
  std::unique_ptr<Impl> impl;
};

// Appends one row of quantities per state to `values` (and, where `friction` is not null, each
// axis' guide friction [N] per state to it): written once each, not zeroed first. `stats` is
// replaced. The states must be finite (a history's samples are; check others with
// require_state_fits) and the workspace made for this model: PreconditionError otherwise.
void evaluate_rows(const Model& model, const StateRows& states, BatchWorkspace& workspace, std::vector<double>& values,
                   std::vector<double>* friction, RowStats& stats);

}  // namespace gantry
