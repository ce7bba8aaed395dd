// How far the tool point moves because the axes' members bend and twist under the loads the
// engine computes (issue 19), how fast each member rings with what it carries, and how long it
// takes to settle. Each axis with [axis.structure] is a uniform Euler-Bernoulli beam
// (gantry/structure/beam.hpp); its loads, formulas and assumptions are in docs/theory.md,
// "Members: deflection, frequency, settling".
#pragma once

#include <vector>

#include "gantry/loads/data.hpp"
#include "gantry/model/state.hpp"

namespace gantry {

// A point load on a member: where along it (from its first support or its clamp) [m], the force
// [N, world], its moment about the member's axis (the line through the axis' calculus centre
// along its direction, +direction) [N*m], on a cantilever its bending moment (the moment about
// the member's section at `at`, its component along the member removed) [N*m, world], and the
// mass that moves with it [kg].
struct MemberLoad {
  double at = 0;
  Vector3 force_W = Vector3::Zero();
  double torque = 0;
  Vector3 bending_W = Vector3::Zero();
  double mass = 0;
};

struct MemberResponse {
  bool present = false;              // the axis has [axis.structure]; nothing else is set without
  double length = 0;                 // span, or a cantilever's free length at the pose [m]
  std::vector<MemberLoad> loads;     // what the member carries (docs/theory.md)
  Vector3 tool_W = Vector3::Zero();  // the tool point's displacement this member causes, world [m]
  double first_Hz = 0;               // first natural frequency (Rayleigh), the lower of the two planes;
                                     // infinity for a cantilever of no free length [Hz]
  double effective_mass = 0;         // the member's own mass as Rayleigh counts it at its load point [kg]
  double settling_amplitude = 0;     // the inertial part of tool_W, released at the end of a move [m]
  double settling_s = 0;             // time to settle within Requirements::settle_to [s]; 0 without it
};

struct StructureResponse {
  Vector3 p_tool_W = Vector3::Zero();  // the tool point at the state [m]
  std::vector<MemberResponse> axis;    // (n_axes)
  Vector3 total_W = Vector3::Zero();   // the members' displacements summed (small, linear) [m]
  double damping = 0.02;               // the damping ratio assumed for the settling times
};

// The tool point at the reference pose: Model::tool_at, or the payload's centre of mass (the
// first payload body's), or else the innermost link's carried centre of mass [m].
Vector3 tool_point_ref(const Model& model);

// Whether any axis has [axis.structure].
bool has_structure(const Model& model);

// Each member's deflection at the tool point and its first frequency at a state, from the loads
// in `data` (evaluate_loads at `state`). settling_amplitude and settling_s are left 0.
StructureResponse member_deflections(const Model& model, const Data& data, const State& state);

// The same, evaluating the loads itself, with the settling: each member's amplitude is the
// difference between its displacement at the state and at the same pose at rest (the inertial
// part, which a trapezoidal profile releases at once at its end), its settling time that
// amplitude's decay e^(-zeta w t) to Requirements::settle_to (vibration.hpp, settling_time).
StructureResponse structure_response(const Model& model, const State& state);

// The largest |total_W| and the longest settling time over a sweep of states: every axis at the
// ends and the middle of its range, at rest velocity, accelerating at +-max(a_max, d_max), the
// payload on and off (3^n x 2^n x 2 states). Exact in the accelerations (at a pose the
// deflection is affine in them, so its norm peaks at a vertex of their box); in the positions
// only at the points swept (a span's deflection peaks at its middle, a cantilever's grows with its
// free length, largest at a range's end; a pose in between may be worse). Velocities are 0:
// a rotary axis' centrifugal loads are not in it.
struct WorstDeflection {
  double total = 0;  // [m]
  State state;       // where
  double settling_s = 0;
  int settling_axis = -1;  // the member that settles last, -1 without settle_to
  State settling_state;
  long states = 0;  // swept
  // per axis (n_axes; 0, rest and infinity for an axis without [axis.structure]): the largest
  // displacement of the tool point its member causes and where, and its lowest first frequency
  // and where
  std::vector<double> axis_max;
  std::vector<State> axis_max_at;
  std::vector<double> axis_min_Hz;
  std::vector<State> axis_min_Hz_at;
};
WorstDeflection worst_deflection(const Model& model);

}  // namespace gantry
