// The model as MuJoCo MJCF, to simulate it or to check its loads with MuJoCo: one MuJoCo body per
// axis, nested base outwards, with its joint (slide or hinge along the axis' direction, through its
// origin, limited to its range) and a motor on it; each of our bodies a welded child with its
// inertial (mass, mass centre, full inertia) and a sphere to see it by (no contacts). Every frame
// coincides with the world at the reference pose, so MuJoCo's qpos are our positions from it and
// mj_inverse gives our drive forces. docs/robot-descriptions.md.
#pragma once

#include <string>
#include <vector>

#include "gantry/model/model.hpp"

namespace gantry {

// the mass [kg] an axis that carries no body gets, at its centre, where MuJoCo needs a mass on every
// moving body: negligible against any gantry's
constexpr double kMjcfEmptyLinkMass = 1e-9;
constexpr double kMjcfEmptyLinkInertia = 1e-12;  // [kg*m^2], each principal moment

struct MjcfExport {
  std::string xml;
  // what the MJCF leaves out (the guides' friction, the [[force]] loads) and the axes given
  // kMjcfEmptyLinkMass; the rollers and the drives' layout are never in it
  std::vector<std::string> notes;
};

// `payload`: whether the payload bodies are in it
MjcfExport model_mjcf(const Model& model, bool payload = true);

}  // namespace gantry
