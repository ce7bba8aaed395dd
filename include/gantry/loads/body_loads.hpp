// Gravitational and inertial loads of each body (paper section 3.3, G_i = m_i g and F_i = m_i a,
// generalised to any motion), plus the user's external loads.
#pragma once

#include "gantry/loads/data.hpp"
#include "gantry/model/state.hpp"

namespace gantry {

// For each body: m g - m a_c at the mass centre and the d'Alembert torque -(I alpha + omega x I omega),
// reduced to the world origin; payload bodies count only when state.payload. External loads are
// added to their body. Needs compute_kinematics; writes body_load_W.
void compute_body_loads(const Model& model, const State& state, Data& data);

}  // namespace gantry
