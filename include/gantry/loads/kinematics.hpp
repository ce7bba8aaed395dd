// Forward kinematics of the chain: link poses, velocities and accelerations, mass centres.
#pragma once

#include "gantry/loads/data.hpp"
#include "gantry/model/state.hpp"

namespace gantry {

// Pose, angular velocity and acceleration of every link and the acceleration of every mass centre.
// The joint screws are those of the reference pose (product of exponentials): link k's pose is
// exp(S_1 q_1) ... exp(S_k q_k). Writes link_pose_W, omega_W, alpha_W, v0_W, a0_W, com_W, com_acc_W.
void compute_kinematics(const Model& model, const State& state, Data& data);

// Pose of the frame the centre, rollers and drive of axis k are fixed to (identity for the base).
const Pose& carrier_pose(const Model& model, const Data& data, int k);

}  // namespace gantry
