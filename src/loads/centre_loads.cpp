#include "gantry/loads/centre_loads.hpp"

#include "gantry/loads/kinematics.hpp"
#include "gantry/loads/preconditions.hpp"
#include "unchecked.hpp"

namespace gantry {

void reduce_loads_to_centres(const Model& model, Data& data) {
  require_data_fits(model, data);
  unchecked::reduce_loads_to_centres(model, data);
}

GANTRY_HOT_CLONES void unchecked::reduce_loads_to_centres(const Model& model, Data& data) {
  const int n = model.n_axes();
  const Axis* axes = model.axes.data();
  const Wrench* link_load = data.link_load_W.data();
  AxisLoads* out = data.axis.data();
  // an axis' support carries its own bodies and everything outboard: suffix sums of the loads at
  // the world origin, base-wards, each moved to the axis' calculus centre (M_O = M_0 - O x F)
  Vector3 F = Vector3::Zero(), M0 = Vector3::Zero();
  for (int k = n - 1; k >= 0; --k) {
    F += link_load[k].force;
    M0 += link_load[k].moment;
    const int link = axes[k].carrier_link(k);
    const Vector3& c = axes[k].centre_at;
    // a carrier that cannot turn only translates the centre
    const Vector3 p_WO = link < 0                 ? c
                         : axes[link].frame_turns ? Vector3(data.link_pose_W[link] * c)
                                                  : Vector3(data.link_pose_W[link].p + c);
    out[k].p_WO = p_WO;
    out[k].centre_load_W.force = F;
    out[k].centre_load_W.moment = M0 - p_WO.cross(F);
  }
}

}  // namespace gantry
