// MuJoCo models and data for the tests that compare with it (libmujoco 2.2.2): owned pointers, a
// model loaded from XML text (MJCF, or URDF, which mj_loadXML reads too) through a virtual file,
// and our drive forces against its inverse dynamics on a model whose joints bear the axes' names.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "gantry/loads/data.hpp"
#include "gantry/loads/evaluate.hpp"
#include "gantry/model/state.hpp"

namespace gantry::test_support {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// the model of `xml`, or null with a test failure naming MuJoCo's message; `name` ends in .xml or
// .urdf as the text is
inline MjModelPtr load_mujoco(const std::string& xml, const char* name = "model.xml") {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) return nullptr;
  const int i = mj_findFileVFS(vfs.get(), name);
  if (i < 0) return nullptr;
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) ADD_FAILURE() << "mj_loadXML: " << error << "\n" << xml;
  return MjModelPtr(m);
}

// the largest difference between our drive force (torque) of each axis and MuJoCo's qfrc_inverse of
// the joint of the axis' name, over the states, relative to max(1 N, |qfrc_inverse|); each state
// evaluated as it says (its payload flag), MuJoCo's model as it is
inline double worst_drive_error(const Model& model, const mjModel* m, const std::vector<State>& states) {
  MjDataPtr d(mj_makeData(m));
  std::vector<int> joint;
  for (const Axis& a : model.axes) {
    joint.push_back(mj_name2id(m, mjOBJ_JOINT, a.name.c_str()));
    EXPECT_GE(joint.back(), 0) << "no joint " << a.name;
    if (joint.back() < 0) return INFINITY;
  }
  Data data(model);
  double worst = 0;
  for (const State& s : states) {
    for (int k = 0; k < model.n_axes(); ++k) {
      d->qpos[m->jnt_qposadr[joint[k]]] = s.q[k];
      d->qvel[m->jnt_dofadr[joint[k]]] = s.v[k];
      d->qacc[m->jnt_dofadr[joint[k]]] = s.a[k];
    }
    mj_inverse(m, d.get());
    evaluate_loads(model, s, data);
    for (int k = 0; k < model.n_axes(); ++k) {
      const double mj = d->qfrc_inverse[m->jnt_dofadr[joint[k]]];
      const double err = std::abs(data.axis[k].drive - mj) / std::max(1.0, std::abs(mj));
      EXPECT_LT(err, 1e-9) << model.axes[k].name << ": ours " << data.axis[k].drive << ", MuJoCo " << mj;
      worst = std::max(worst, err);
    }
  }
  return worst;
}

}  // namespace gantry::test_support
