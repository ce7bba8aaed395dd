#include "gantry/loads/kinematics.hpp"

#include <cmath>

#include "gantry/loads/preconditions.hpp"
#include "unchecked.hpp"

namespace gantry {
namespace {

// Rotation by q about the unit vector u (Rodrigues' formula), written entry by entry: Eigen's
// comma initializer costs more than the formula here.
GANTRY_HOT_INLINE Matrix3 rotation_about(const Vector3& u, double q) {
  double s, c;
  unchecked::sin_cos(q, s, c);
  const double t = 1 - c;
  Matrix3 R;
  R(0, 0) = t * u.x() * u.x() + c, R(0, 1) = t * u.x() * u.y() - s * u.z(), R(0, 2) = t * u.x() * u.z() + s * u.y();
  R(1, 0) = t * u.x() * u.y() + s * u.z(), R(1, 1) = t * u.y() * u.y() + c, R(1, 2) = t * u.y() * u.z() - s * u.x();
  R(2, 0) = t * u.x() * u.z() - s * u.y(), R(2, 1) = t * u.y() * u.z() + s * u.x(), R(2, 2) = t * u.z() * u.z() + c;
  return R;
}

}  // namespace

void compute_kinematics(const Model& model, const State& state, Data& data) {
  require_state_fits(model, state);
  require_data_fits(model, data);
  unchecked::compute_kinematics(model, state, data);
}

GANTRY_HOT_CLONES void unchecked::compute_kinematics(const Model& model, const State& state, Data& data) {
  Pose pose;  // of the base
  Vector3 omega = Vector3::Zero(), alpha = Vector3::Zero(), v0 = Vector3::Zero(), a0 = Vector3::Zero();
  bool turned = false;  // a rotary axis inboard has turned the frame: pose.R may differ from I
  const Axis* axes = model.axes.data();
  const double *qs = state.q.data(), *vs = state.v.data(), *as = state.a.data();
  for (int k = 0, n = model.n_axes(); k < n; ++k) {
    const Axis& axis = axes[k];
    const double q = qs[k], qd = vs[k], qdd = as[k];
    if (!axis.frame_turns) {
      // a linear axis with no rotary one inboard: the frame only translates (R = I, omega = 0),
      // which is most of a gantry's joints and needs no products at all
      const Vector3& d = axis.direction;
      a0 += d * qdd;
      v0 += d * qd;
      pose.p += d * q;
    } else if (!turned) {
      // the first rotary axis: the parent frame is the world's translated (R = I, omega = 0), so
      // the screw is the reference one and the motion cross products with omega vanish
      const Vector3& d = axis.direction;
      const Vector3 s_v = axis.origin.cross(d) + pose.p.cross(d);  // (pose * origin) x d
      alpha = d * qdd;
      a0 += s_v * qdd + v0.cross(d * qd);
      omega = d * qd;
      v0 += s_v * qd;
      pose.R = rotation_about(d, q);
      pose.p += axis.origin - pose.R * axis.origin;
      turned = true;
    } else {
      // the joint screw S = (w; v0) in world axes at the current pose of the parent
      const Vector3 d = pose.R * axis.direction;
      Vector3 s_w = Vector3::Zero(), s_v = d;
      if (axis.kind == AxisKind::rotary) {
        s_w = d;
        s_v = (pose * axis.origin).cross(d);
      }
      // spatial acceleration: A_k = A_{k-1} + S qdd + V_{k-1} x (S qd)   (motion cross product)
      alpha += s_w * qdd + omega.cross(s_w * qd);
      a0 += s_v * qdd + omega.cross(s_v * qd) + v0.cross(s_w * qd);
      omega += s_w * qd;
      v0 += s_v * qd;
      // exp of the joint screw times q applied to the pose so far: a translation along the
      // direction, or a rotation about the line (origin, direction)
      if (axis.kind == AxisKind::linear) {
        pose.p += d * q;
      } else {
        const Matrix3 R = rotation_about(axis.direction, q);
        pose.p += pose.R * (axis.origin - R * axis.origin);
        pose.R = pose.R * R;
      }
    }
    if (axis.frame_turns) {
      data.link_pose_W[k] = pose;
      data.omega_W[k] = omega;
      data.alpha_W[k] = alpha;
    } else {
      // R = I and omega = alpha = 0 for good: Data's constructor wrote them
      data.link_pose_W[k].p = pose.p;
    }
    data.v0_W[k] = v0;
    data.a0_W[k] = a0;
  }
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
