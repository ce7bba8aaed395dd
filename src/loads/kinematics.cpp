#include "gantry/loads/kinematics.hpp"

#include <cmath>

namespace gantry {
namespace {

// exp of the joint screw times q applied to the pose so far: a translation along d, or a rotation
// about the line (o, d) (Rodrigues' formula). The translation needs no matrix product, which is
// most of a gantry's joints.
void apply_joint_motion(const Axis& axis, double q, Pose& pose) {
  if (axis.kind == AxisKind::linear) {
    pose.p += pose.R * (axis.direction * q);
    return;
  }
  const Vector3& u = axis.direction;
  const double c = std::cos(q), s = std::sin(q), t = 1 - c;
  Matrix3 R;
  R << t * u.x() * u.x() + c, t * u.x() * u.y() - s * u.z(), t * u.x() * u.z() + s * u.y(),  //
      t * u.x() * u.y() + s * u.z(), t * u.y() * u.y() + c, t * u.y() * u.z() - s * u.x(),   //
      t * u.x() * u.z() - s * u.y(), t * u.y() * u.z() + s * u.x(), t * u.z() * u.z() + c;
  pose = compose(pose, Pose{R, axis.origin - R * axis.origin});
}

}  // namespace

const Pose& carrier_pose(const Model& model, const Data& data, int k) {
  static const Pose base{};
  const int link = model.axes[k].carrier_link(k);
  return link < 0 ? base : data.link_pose_W[link];
}

void compute_kinematics(const Model& model, const State& state, Data& data) {
  Pose pose;  // of the base
  Vector3 omega = Vector3::Zero(), alpha = Vector3::Zero(), v0 = Vector3::Zero(), a0 = Vector3::Zero();
  for (int k = 0; k < model.n_axes(); ++k) {
    const Axis& axis = model.axes[k];
    // the joint screw S = (w; v0) in world axes at the current pose of the parent
    const Vector3 d = pose.R * axis.direction;
    Vector3 s_w = Vector3::Zero(), s_v = d;
    if (axis.kind == AxisKind::rotary) {
      const Vector3 o = pose * axis.origin;
      s_w = d;
      s_v = o.cross(d);
    }
    const double qd = state.v[k], qdd = state.a[k];
    // spatial acceleration: A_k = A_{k-1} + S qdd + V_{k-1} x (S qd)   (motion cross product)
    alpha += s_w * qdd + omega.cross(s_w * qd);
    a0 += s_v * qdd + omega.cross(s_v * qd) + v0.cross(s_w * qd);
    omega += s_w * qd;
    v0 += s_v * qd;
    apply_joint_motion(axis, state.q[k], pose);
    data.link_pose_W[k] = pose;
    data.omega_W[k] = omega;
    data.alpha_W[k] = alpha;
    data.v0_W[k] = v0;
    data.a0_W[k] = a0;
  }
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const int k = model.bodies[b].axis;
    const Vector3 c = data.link_pose_W[k] * model.bodies[b].com;
    const Vector3 w = data.omega_W[k];
    // material acceleration of a point from the spatial one: a = a0 + alpha x c + w x (v0 + w x c)
    data.com_W[b] = c;
    data.com_acc_W[b] = data.a0_W[k] + data.alpha_W[k].cross(c) + w.cross(data.v0_W[k] + w.cross(c));
  }
}

}  // namespace gantry
