// The FP 4 reference through the installed library: the reduced moment about y at O3 (axis X)
// in the paper's sense case, 2318.3 N*m by the corrected method (README, docs/theory.md).
#include <cmath>
#include <cstdio>

#include "gantry/gantry.hpp"

int main() {
  const gantry::Model model = gantry::load_reference();
  gantry::Data data(model);
  gantry::State state = gantry::State::rest(model);
  for (int k = 0; k < model.n_axes(); ++k) state.a[static_cast<size_t>(k)] = model.axes[static_cast<size_t>(k)].a_max;
  gantry::evaluate_loads(model, state, data);
  const double My = data.axis[0].centre_load_W.moment.y();
  std::printf("O3 My = %.1f N*m\n", My);
  return std::abs(My - 2318.3) < 0.05 ? 0 : 1;
}
