// The plugin's one registration entry point: the types it adds to strand's registry, one of
// each kind.
#include "backward_euler.hpp"
#include "core/plugin/plugin_api.hpp"
#include "exponential_rise.hpp"
#include "hinge_pd.hpp"
#include "hinge_spring.hpp"
#include "nodal_load.hpp"
#include "roller.hpp"

namespace {

void register_example(strand::Registrar& registrar) {
  registrar.add(example::hinge_spring_type());          // element
  registrar.add_controller(example::hinge_pd_type());   // controller
  registrar.add_load(example::nodal_load_type());       // load
  registrar.add(example::roller_type());                // constraint
  registrar.add(example::exponential_rise_type());      // function
  registrar.add(example::backward_euler_type());        // integrator
}

}  // namespace

STRAND_PLUGIN("example", "1.0.0", register_example)
