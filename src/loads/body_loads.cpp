#include "gantry/loads/body_loads.hpp"

#include "gantry/loads/kinematics.hpp"
#include "gantry/loads/preconditions.hpp"
#include "unchecked.hpp"

namespace gantry {
namespace {

// gravity G = m g and d'Alembert force -m a at the mass centre (paper 3.3: G_i = m_i g,
// F_i = m_i a) and the d'Alembert torque about it (paper 3.2, M_z4 = J eps4, generalised),
// reduced to the world origin. A link whose frame cannot turn has no torque term.
// `one_turn`: a single rotary axis at or inboard of link k turns its frame (about its own fixed
// direction), so that omega and alpha lie along that direction and R^T leaves them unchanged.
GANTRY_HOT_INLINE Wrench rigid_body_load(const Model& model, const Data& data, int k, double mass,
                                         const Vector3& com_ref, const Matrix3& inertia, bool one_turn = false) {
  const Axis& axis = model.axes[k];
  const Vector3 g = model.gravity_W();
  if (!axis.frame_turns) {
    // R = I, omega = alpha = 0: every point accelerates with a0
    const Vector3 c = data.link_pose_W[k].p + com_ref;
    return wrench_of_force_at(mass * (g - data.a0_W[k]), c);
  }
  const Matrix3& R = data.link_pose_W[k].R;
  const Vector3 c = unchecked::link_point_W(data, k, com_ref);
  Wrench load = wrench_of_force_at(mass * (g - unchecked::link_point_acc_W(data, k, c)), c);
  // Euler's equations in the link frame, where the inertia is constant: R (I a_L + w_L x I w_L)
  // with w_L = R^T w, a_L = R^T alpha (two rotations in, one out, instead of forming R I R^T);
  // under a single rotary axis w and alpha lie along its direction, which R^T leaves in place
  const Vector3& w = data.omega_W[k];
  const Vector3& a = data.alpha_W[k];
  if (one_turn) {
    load.moment -= R * (inertia * a + w.cross(inertia * w));
  } else {
    const Vector3 w_L = R.transpose() * w, a_L = R.transpose() * a;
    load.moment -= R * (inertia * a_L + w_L.cross(inertia * w_L));
  }
  return load;
}

}  // namespace

void compute_link_loads(const Model& model, const State& state, Data& data) {
  require_data_fits(model, data);  // the state is read for its payload flag only
  unchecked::compute_link_loads(model, state, data);
}

GANTRY_HOT_CLONES void unchecked::compute_link_loads(const Model& model, const State& state, Data& data) {
  int rotary = 0;  // rotary axes at or inboard of k
  for (int k = 0, n = model.n_axes(); k < n; ++k) {
    const Axis& axis = model.axes[k];
    rotary += axis.kind == AxisKind::rotary;
    // the bodies the link carries, lumped with or without the payload (one evaluation either way)
    const LumpedBody& body = state.payload ? axis.carried_all : axis.carried;
    if (body.mass > 0)
      data.link_load_W[k] = rigid_body_load(model, data, k, body.mass, body.com, body.inertia, rotary == 1);
    else
      data.link_load_W[k] = Wrench{};
  }
  for (const ExternalLoad& ext : model.loads) {
    const Body& body = model.bodies[ext.body];
    if (body.payload && !state.payload) continue;
    const Pose& X = data.link_pose_W[body.axis];
    Wrench load = wrench_of_force_at(X.R * ext.force, X * ext.point);
    load.moment += X.R * ext.moment;
    data.link_load_W[body.axis] += load;
  }
}

Wrench body_load_W(const Model& model, const State& state, const Data& data, int b) {
  require_body_index(model, b);
  require_data_fits(model, data);
  const Body& body = model.bodies[b];
  if (body.payload && !state.payload) return Wrench{};
  return rigid_body_load(model, data, body.axis, body.mass, body.com, body.inertia);
}

}  // namespace gantry
