// The steps of one evaluation without their argument checks, for evaluate_loads, which checks
// the state and data once instead of once per step. Private to the library.
#pragma once

#include "gantry/loads/data.hpp"
#include "gantry/model/state.hpp"

// The hot functions of one evaluation are compiled twice, for the baseline x86-64 and for
// x86-64-v3 (AVX2, FMA), and the loader picks the one the CPU runs (GCC's target_clones, an ifunc
// on glibc). The build keeps no -march flag, so the library still runs on any x86-64; where the
// CPU has AVX2 the roller maps' block products take four rows per instruction instead of two, and
// the three-operand encoding drops most register copies. Results may differ from the baseline
// clone's in the last bits (FMA rounds once). Other compilers and targets get one plain version,
// as does a build configured with -DGANTRY_HOT_CLONES=OFF (to measure the baseline alone).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__gnu_linux__) && \
    !defined(GANTRY_NO_HOT_CLONES)
#define GANTRY_HOT_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#define GANTRY_HOT_CLONES_ON 1
#else
#define GANTRY_HOT_CLONES
#endif
// for the helpers of those functions, so that each clone gets its own copy of them
#if defined(__GNUC__)
#define GANTRY_HOT_INLINE [[gnu::always_inline]] inline
#else
#define GANTRY_HOT_INLINE inline
#endif

#include <cmath>

namespace gantry::unchecked {

// sin q and cos q from one call where the compiler has one (GCC turned only some sin-cos pairs
// into it by itself)
GANTRY_HOT_INLINE void sin_cos(double q, double& s, double& c) {
#if defined(__GNUC__) && !defined(__clang__)
  __builtin_sincos(q, &s, &c);
#else
  s = std::sin(q), c = std::cos(q);
#endif
}

// evaluate_loads without its checks, for a caller that made data for the model and knows the
// state to be sized and finite (compute_load_history)
void evaluate_loads(const Model& model, const State& state, Data& data);

void compute_kinematics(const Model& model, const State& state, Data& data);
void compute_link_loads(const Model& model, const State& state, Data& data);
void reduce_loads_to_centres(const Model& model, Data& data);
void distribute_loads(const Model& model, Data& data);

// the helpers of gantry/loads/kinematics.hpp, for indices the caller knows to be in range
inline const Pose& carrier_pose(const Model& model, const Data& data, int k) {
  static const Pose base{};
  const int link = model.axes[k].carrier_link(k);
  return link < 0 ? base : data.link_pose_W[link];
}
inline bool carrier_turns(const Model& model, int k) {
  const int link = model.axes[k].carrier_link(k);
  return link >= 0 && model.axes[link].frame_turns;
}
inline Vector3 link_point_W(const Data& data, int k, const Vector3& p_ref) { return data.link_pose_W[k] * p_ref; }
// material acceleration of a point from the spatial one: a = a0 + alpha x c + w x (v0 + w x c)
inline Vector3 link_point_acc_W(const Data& data, int k, const Vector3& c) {
  const Vector3& w = data.omega_W[k];
  return data.a0_W[k] + data.alpha_W[k].cross(c) + w.cross(data.v0_W[k] + w.cross(c));
}

}  // namespace gantry::unchecked
