#include "gantry/loads/body_loads.hpp"

#include "gantry/loads/kinematics.hpp"
#include "gantry/loads/preconditions.hpp"
#include "steps.hpp"
#include "unchecked.hpp"

namespace gantry {

void compute_link_loads(const Model& model, const State& state, Data& data) {
  require_data_fits(model, data);  // the state is read for its payload flag only
  unchecked::compute_link_loads(model, state, data);
}

GANTRY_HOT_CLONES void unchecked::compute_link_loads(const Model& model, const State& state, Data& data) {
  ScalarSteps w(&state, data);
  link_loads_step(model, w);
}

Wrench body_load_W(const Model& model, const State& state, const Data& data, int b) {
  require_body_index(model, b);
  require_data_fits(model, data);
  const Body& body = model.bodies[b];
  if (body.payload && !state.payload) return Wrench{};
  Wrench load;
  unchecked::rigid_body_load(model, unchecked::ScalarView(data), body.axis, body.mass, body.com, body.inertia, false,
                             model.gravity_W(), load.force, load.moment);
  return load;
}

}  // namespace gantry
