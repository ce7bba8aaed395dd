#include "gantry/loads/evaluate.hpp"

#include "gantry/loads/preconditions.hpp"
#include "gantry/model/finalize.hpp"
#include "unchecked.hpp"

namespace gantry {

Data::Data(const Model& model)
    : link_pose_W(model.axes.size()),
      omega_W(model.axes.size(), Vector3::Zero()),
      alpha_W(model.axes.size(), Vector3::Zero()),
      v0_W(model.axes.size(), Vector3::Zero()),
      a0_W(model.axes.size(), Vector3::Zero()),
      link_load_W(model.axes.size()),
      axis(model.axes.size()) {
  GANTRY_THROW_UNLESS(derived_fits(model),
                      "the model's derived data does not match its description: compile it (compile, or "
                      "finalize_model after a change) before it is evaluated");
  for (size_t k = 0; k < model.axes.size(); ++k) {
    axis[k].rollers.resize(model.axes[k].rollers.size());
    axis[k].per_drive_N.resize(static_cast<size_t>(model.axes[k].drive.count));
  }
}

void evaluate_loads(const Model& model, const State& state, Data& data) {
  require_state_fits(model, state);
  require_data_fits(model, data);
  unchecked::evaluate_loads(model, state, data);
}

void unchecked::evaluate_loads(const Model& model, const State& state, Data& data) {
  unchecked::compute_kinematics(model, state, data);
  unchecked::compute_link_loads(model, state, data);
  unchecked::reduce_loads_to_centres(model, data);
  unchecked::distribute_loads(model, data);
}

}  // namespace gantry
