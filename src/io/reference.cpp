#include "gantry/io/scenario.hpp"

namespace gantry {

Model load_reference() { return compile_scenario(embedded_fp4_toml(), kReferenceFile); }

}  // namespace gantry
