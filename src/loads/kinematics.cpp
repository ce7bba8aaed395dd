#include "gantry/loads/kinematics.hpp"

#include <cmath>

#include "gantry/loads/preconditions.hpp"
#include "steps.hpp"
#include "unchecked.hpp"

namespace gantry {

void compute_kinematics(const Model& model, const State& state, Data& data) {
  require_state_fits(model, state);
  require_data_fits(model, data);
  unchecked::compute_kinematics(model, state, data);
}

GANTRY_HOT_CLONES void unchecked::compute_kinematics(const Model& model, const State& state, Data& data) {
  ScalarSteps w(&state, data);
  kinematics_step(model, w);
}

Vector3 link_point_W(const Data& data, int k, const Vector3& p_ref) {
  GANTRY_THROW_UNLESS(k >= 0 && static_cast<size_t>(k) < data.link_pose_W.size(), "no such link");
  return unchecked::link_point_W(data, k, p_ref);
}

Vector3 link_point_acc_W(const Data& data, int k, const Vector3& c) {
  GANTRY_THROW_UNLESS(k >= 0 && static_cast<size_t>(k) < data.a0_W.size() && data.omega_W.size() == data.a0_W.size() &&
                          data.alpha_W.size() == data.a0_W.size() && data.v0_W.size() == data.a0_W.size(),
                      "no such link");
  return unchecked::link_point_acc_W(data, k, c);
}

Vector3 body_com_W(const Model& model, const Data& data, int b) {
  require_body_index(model, b);
  return link_point_W(data, model.bodies[b].axis, model.bodies[b].com);
}

Vector3 body_com_acc_W(const Model& model, const Data& data, int b) {
  require_body_index(model, b);
  return link_point_acc_W(data, model.bodies[b].axis, body_com_W(model, data, b));
}

}  // namespace gantry
