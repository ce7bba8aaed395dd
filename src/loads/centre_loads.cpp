#include "gantry/loads/centre_loads.hpp"

#include "gantry/loads/kinematics.hpp"
#include "gantry/loads/preconditions.hpp"
#include "steps.hpp"
#include "unchecked.hpp"

namespace gantry {

void reduce_loads_to_centres(const Model& model, Data& data) {
  require_data_fits(model, data);
  unchecked::reduce_loads_to_centres(model, data);
}

GANTRY_HOT_CLONES void unchecked::reduce_loads_to_centres(const Model& model, Data& data) {
  ScalarSteps w(nullptr, data);  // the reduction reads no state
  centre_loads_step(model, w);
}

}  // namespace gantry
