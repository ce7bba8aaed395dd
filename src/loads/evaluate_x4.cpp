#include "evaluate_x4.hpp"

#if defined(GANTRY_HAS_LANES4)
#include <cmath>

#include "gantry/loads/roller_solver.hpp"
#include "roller_warm_start.hpp"

namespace gantry::unchecked {

DataX4::DataX4(const Model& model)
    : state(model.axes.size(), AxisStateX4{splat(0), splat(0), splat(0)}),
      R(model.axes.size(), identity3()),
      p(model.axes.size(), zero3()),
      omega(model.axes.size(), zero3()),
      alpha(model.axes.size(), zero3()),
      v0(model.axes.size(), zero3()),
      a0(model.axes.size(), zero3()),
      link_force(model.axes.size(), zero3()),
      link_moment(model.axes.size(), zero3()),
      axis(model.axes.size()) {
  for (size_t k = 0; k < model.axes.size(); ++k)
    axis[k].rollers.assign(model.axes[k].rollers.size(), RollerLoadX4{splat(0), splat(0)});
}

namespace {

// kinematics.cpp's rotation_about, for an angle per lane
GANTRY_HOT_INLINE M3x4 rotation_about(const Vector3& u, Lanes4 q) {
  Lanes4 s, c;
  for (int i = 0; i < 4; ++i) {
    double si, ci;
    sin_cos(q[i], si, ci);
    s[i] = si, c[i] = ci;
  }
  const Lanes4 t = 1 - c;
  M3x4 R;
  R.m[0][0] = t * u.x() * u.x() + c, R.m[0][1] = t * u.x() * u.y() - s * u.z(),
  R.m[0][2] = t * u.x() * u.z() + s * u.y();
  R.m[1][0] = t * u.x() * u.y() + s * u.z(), R.m[1][1] = t * u.y() * u.y() + c,
  R.m[1][2] = t * u.y() * u.z() - s * u.x();
  R.m[2][0] = t * u.x() * u.z() - s * u.y(), R.m[2][1] = t * u.y() * u.z() + s * u.x(),
  R.m[2][2] = t * u.z() * u.z() + c;
  return R;
}

// compute_kinematics (kinematics.cpp), branch for branch
GANTRY_HOT_INLINE void kinematics(const Model& model, DataX4& d) {
  M3x4 R = identity3();
  V3x4 p = zero3(), omega = zero3(), alpha = zero3(), v0 = zero3(), a0 = zero3();
  bool turned = false;
  for (int k = 0, n = model.n_axes(); k < n; ++k) {
    const Axis& axis = model.axes[k];
    const Vector3& dir = axis.direction;
    const Lanes4 q = d.state[k].q, qd = d.state[k].v, qdd = d.state[k].a;
    if (!axis.frame_turns) {
      a0 += scaled(dir, qdd);
      v0 += scaled(dir, qd);
      p += scaled(dir, q);
    } else if (!turned) {
      const V3x4 s_v = splat3(axis.origin.cross(dir)) + cross(p, splat3(dir));
      alpha = scaled(dir, qdd);
      a0 += s_v * qdd + cross(v0, scaled(dir, qd));
      omega = scaled(dir, qd);
      v0 += s_v * qd;
      R = rotation_about(dir, q);
      p += splat3(axis.origin) - R * axis.origin;
      turned = true;
    } else {
      const V3x4 d_W = R * dir;
      V3x4 s_w = zero3(), s_v = d_W;
      if (axis.kind == AxisKind::rotary) {
        s_w = d_W;
        s_v = cross(R * axis.origin + p, d_W);
      }
      alpha += s_w * qdd + cross(omega, s_w * qd);
      a0 += s_v * qdd + cross(omega, s_v * qd) + cross(v0, s_w * qd);
      omega += s_w * qd;
      v0 += s_v * qd;
      if (axis.kind == AxisKind::linear) {
        p += d_W * q;
      } else {
        const M3x4 R_joint = rotation_about(dir, q);
        p += R * (splat3(axis.origin) - R_joint * axis.origin);
        R = R * R_joint;
      }
    }
    if (axis.frame_turns) {
      d.R[k] = R;
      d.omega[k] = omega;
      d.alpha[k] = alpha;
    }
    d.p[k] = p;
    d.v0[k] = v0;
    d.a0[k] = a0;
  }
}

// body_loads.cpp's rigid_body_load: gravity (g, splat) and the d'Alembert force and torque of a
// lumped body, reduced to the world origin
GANTRY_HOT_INLINE void rigid_body_load(const Model& model, const DataX4& d, int k, const LumpedBody& body,
                                       bool one_turn, const V3x4& g, V3x4& force, V3x4& moment) {
  const Axis& axis = model.axes[k];
  const Lanes4 mass = splat(body.mass);
  if (!axis.frame_turns) {
    const V3x4 c = d.p[k] + splat3(body.com);
    force = (g - d.a0[k]) * mass;
    moment = cross(c, force);
    return;
  }
  const M3x4& R = d.R[k];
  const V3x4 c = R * body.com + d.p[k];
  const V3x4& w = d.omega[k];
  const V3x4& al = d.alpha[k];
  const V3x4 acc = d.a0[k] + cross(al, c) + cross(w, d.v0[k] + cross(w, c));
  force = (g - acc) * mass;
  moment = cross(c, force);
  if (one_turn) {
    moment -= R * (body.inertia * al + cross(w, body.inertia * w));
  } else {
    const V3x4 w_L = transpose_times(R, w), a_L = transpose_times(R, al);
    moment -= R * (body.inertia * a_L + cross(w_L, body.inertia * w_L));
  }
}

// compute_link_loads (body_loads.cpp)
GANTRY_HOT_INLINE void link_loads(const Model& model, DataX4& d) {
  const V3x4 g = splat3(model.gravity_W());
  int rotary = 0;
  for (int k = 0, n = model.n_axes(); k < n; ++k) {
    const Axis& axis = model.axes[k];
    rotary += axis.kind == AxisKind::rotary;
    const LumpedBody& body = d.payload ? axis.carried_all : axis.carried;
    if (body.mass > 0)
      rigid_body_load(model, d, k, body, rotary == 1, g, d.link_force[k], d.link_moment[k]);
    else
      d.link_force[k] = d.link_moment[k] = zero3();
  }
  for (const ExternalLoad& ext : model.loads) {
    const Body& body = model.bodies[ext.body];
    if (body.payload && !d.payload) continue;
    const M3x4& R = d.R[body.axis];
    const V3x4 force = R * ext.force, point = R * ext.point + d.p[body.axis];
    d.link_force[body.axis] += force;
    d.link_moment[body.axis] += cross(point, force) + R * ext.moment;
  }
}

// reduce_loads_to_centres (centre_loads.cpp): suffix sums at the world origin, moved to each
// axis' calculus centre
GANTRY_HOT_INLINE void centre_loads(const Model& model, DataX4& d) {
  V3x4 F = zero3(), M0 = zero3();
  for (int k = model.n_axes() - 1; k >= 0; --k) {
    F += d.link_force[k];
    M0 += d.link_moment[k];
    const Axis& axis = model.axes[k];
    const int link = axis.carrier_link(k);
    const Vector3& c = axis.centre_at;
    const V3x4 p_WO = link < 0                       ? splat3(c)
                      : model.axes[link].frame_turns ? d.R[link] * c + d.p[link]
                                                     : d.p[link] + splat3(c);
    const V3x4 M = M0 - cross(p_WO, F);
    Lanes4* out = d.axis[k].centre;
    out[0] = F.x, out[1] = F.y, out[2] = F.z, out[3] = M.x, out[4] = M.y, out[5] = M.z;
  }
}

// The rollers' reactions to the scaled guide load sb (raw: the load as split_drive_load gives
// it), written per unknown into x; whether every lane balances. The last piece is tried for the
// four lanes at once; where it fails for any, each lane is solved as distribute_loads would, in
// lane order.
GANTRY_HOT_INLINE bool roller_reactions(const RollerSystem& sys, const Lanes4* raw, const Lanes4* sb, Lanes4 norm_sq,
                                        int& piece, Lanes4* x) {
  // roller_warm_start.hpp's solve_in_piece, a lane per state: the unbalanced part, then the
  // piece's inequalities, with the same squared tests
  Lanes4 u_sq = splat(0);
  for (Eigen::Index r = 0, rows = sys.left_null.rows(); r < rows; ++r) {
    Lanes4 v = sys.left_null(r, 0) * sb[0];
    for (Eigen::Index c = 1; c < 6; ++c) v += sys.left_null(r, c) * sb[c];
    u_sq += v * v;
  }
  const Mask4 balanced = u_sq <= 1e-18 * norm_sq + 1e-24;
  const size_t unknowns = static_cast<size_t>(sys.A.cols());
  if (piece >= 0 && piece < static_cast<int>(sys.pieces.size()) && every_lane(balanced)) {
    const RollerPiece& pc = sys.pieces[piece];
    if (pc.spans) {
      const Lanes4 tol_sq = (1 - 1e-9) * 1e-24 * norm_sq, zero = splat(0);
      Mask4 below = {0, 0, 0, 0};
      const double* g = pc.G.data();
      for (Eigen::Index r = 0, rows = pc.G.rows(); r < rows; ++r, g += 6) {
        Lanes4 y = g[0] * sb[0];
        for (int c = 1; c < 6; ++c) y += g[c] * sb[c];
        below |= (y < zero) & (y * y > tol_sq);
      }
      if (!any_lane(below)) {
        const double* m = pc.X.data();
        for (size_t u = 0; u < unknowns; ++u, m += 6) {
          Lanes4 y = m[0] * sb[0];
          for (int c = 1; c < 6; ++c) y += m[c] * sb[c];
          const Lanes4 f = splat(sys.floor_blocks[u]);
          x[u] = y < f ? f : y;  // keeps a NaN, as std::max(y, 0.0)
        }
        return true;
      }
    }
  }
  bool all_balanced = true;
  for (int lane = 0; lane < 4; ++lane) {
    Vector6 b;
    for (int c = 0; c < 6; ++c) b[c] = raw[c][lane];
    double x_piece[kMaxRollerUnknowns];
    const double* xs = x_piece;
    double unbalanced;
    RollerSolution sol;
    if (!solve_in_piece(sys, scaled_load(sys, b.data()), piece, x_piece, unbalanced)) {
      sol = solve_roller_reactions(sys, b, &piece);
      xs = sol.x.data();
      all_balanced &= sol.balanced;
    }
    for (size_t u = 0; u < unknowns; ++u) x[u][lane] = xs[u];
  }
  return all_balanced;
}

// distribute_loads (distribution.cpp) for axis k: the drive's share, then the rollers', then the
// guide's friction
GANTRY_HOT_INLINE void distribute(const Model& model, DataX4& d, int k) {
  const Axis& axis = model.axes[k];
  AxisLoadsX4& out = d.axis[k];
  const int link = axis.carrier_link(k);
  const bool turns = link >= 0 && model.axes[link].frame_turns;
  V3x4 F{out.centre[0], out.centre[1], out.centre[2]}, M{out.centre[3], out.centre[4], out.centre[5]};
  if (turns) F = transpose_times(d.R[link], F), M = transpose_times(d.R[link], M);
  V3x4 guide_F = F;
  if (axis.kind == AxisKind::linear) {
    const Vector3& dir = axis.direction;
    out.drive = -dot(F, dir);
    const V3x4 reaction = scaled(dir, out.drive);
    guide_F += reaction;
    M += cross(splat3(axis.drive.p_OD), reaction);
  } else {
    const Vector3 p_OA = axis.origin - axis.centre_at;
    out.drive = -dot(M - cross(splat3(p_OA), F), axis.direction);
    M += scaled(axis.direction, out.drive);
  }
  const Lanes4 raw[6] = {-guide_F.x, -guide_F.y, -guide_F.z, -M.x, -M.y, -M.z};
  Lanes4 radial_sum = splat(0);
  const size_t n_rollers = axis.rollers.size();
  if (n_rollers != 0) {
    const RollerSystem& sys = axis.guide;
    const Lanes4 inv_L = splat(sys.inv_length_scale);
    const Lanes4 sb[6] = {raw[0], raw[1], raw[2], raw[3] * inv_L, raw[4] * inv_L, raw[5] * inv_L};
    const Lanes4 norm_sq =
        sb[0] * sb[0] + sb[1] * sb[1] + sb[2] * sb[2] + sb[3] * sb[3] + sb[4] * sb[4] + sb[5] * sb[5];
    Lanes4 x[kMaxRollerUnknowns];
    out.balanced = roller_reactions(sys, raw, sb, norm_sq, out.roller_piece, x);
    // the unknowns in build_roller_system's order: each roller's radial load, then its axial one
    // where it has one
    const Lanes4* xu = x;
    for (size_t i = 0; i < n_rollers; ++i) {
      RollerLoadX4& r = out.rollers[i];
      r.radial_N = *xu++;
      r.axial_N = axis.rollers[i].has_axial ? *xu++ : splat(0);
      radial_sum += abs_lanes(r.radial_N);
    }
  } else {
    const Lanes4 sq = raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2];
    for (int i = 0; i < 4; ++i) radial_sum[i] = std::sqrt(sq[i]);
  }
  out.friction_N = axis.kind == AxisKind::linear ? model.friction * radial_sum : splat(0);
}

}  // namespace

bool evaluate_x4_pays_off() {
#if defined(GANTRY_HOT_CLONES_ON)
  // the test of the ifunc resolver that picks the x86-64-v3 clones
  static const bool wide = __builtin_cpu_supports("x86-64-v3");
  return wide;
#elif defined(__clang__)
  return true;
#else
  return false;
#endif
}

GANTRY_HOT_CLONES void evaluate_loads_x4(const Model& model, DataX4& data) {
  kinematics(model, data);
  link_loads(model, data);
  centre_loads(model, data);
  for (int k = 0, n = model.n_axes(); k < n; ++k) distribute(model, data, k);
}

}  // namespace gantry::unchecked

#endif
