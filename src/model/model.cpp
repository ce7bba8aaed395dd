#include "gantry/model/model.hpp"

#include "gantry/model/state.hpp"

namespace gantry {

int Description::axis_index(const std::string& n) const {
  for (int k = 0; k < n_axes(); ++k)
    if (axes[k].name == n) return k;
  return -1;
}

int Description::body_index(const std::string& n) const {
  for (int b = 0; b < static_cast<int>(bodies.size()); ++b)
    if (bodies[b].name == n) return b;
  return -1;
}

State State::rest(const Model& model) {
  const auto n = static_cast<size_t>(model.n_axes());
  return State{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), true};
}

}  // namespace gantry
