#include "gantry/loads/body_loads.hpp"

namespace gantry {

void compute_body_loads(const Model& model, const State& state, Data& data) {
  const Vector3 g = model.gravity_W();
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.payload && !state.payload) {
      data.body_load_W[b] = Wrench{};
      continue;
    }
    const int k = body.axis;
    const Matrix3& R = data.link_pose_W[k].R;
    const Vector3& w = data.omega_W[k];
    // I_W x = R I R^T x, as three matrix-vector products (cheaper than forming I_W)
    const auto I_W = [&](const Vector3& x) -> Vector3 { return R * (body.inertia * (R.transpose() * x)); };
    // gravity G = m g and d'Alembert force -m a at the mass centre (paper 3.3: G_i = m_i g, F_i = m_i a)
    const Vector3 force = body.mass * (g - data.com_acc_W[b]);
    // d'Alembert torque about the mass centre (paper 3.2, M_z4 = J eps4, generalised)
    const Vector3 torque = -(I_W(data.alpha_W[k]) + w.cross(I_W(w)));
    Wrench load = wrench_of_force_at(force, data.com_W[b]);
    load.moment += torque;
    data.body_load_W[b] = load;
  }
  for (const ExternalLoad& ext : model.loads) {
    const Body& body = model.bodies[ext.body];
    if (body.payload && !state.payload) continue;
    const Pose& X = data.link_pose_W[body.axis];
    Wrench load = wrench_of_force_at(X.R * ext.force, X * ext.point);
    load.moment += X.R * ext.moment;
    data.body_load_W[ext.body] += load;
  }
}

}  // namespace gantry
