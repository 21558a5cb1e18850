// The plugin's one registration entry point: the types it adds to strand's registry.
#include "core/plugin/plugin_api.hpp"
#include "hinge_pd.hpp"
#include "hinge_spring.hpp"

namespace {

void register_example(strand::Registrar& registrar) {
  registrar.add(example::hinge_spring_type());
  registrar.add_controller(example::hinge_pd_type());
}

}  // namespace

STRAND_PLUGIN("example", "1.0.0", register_example)
