// Registers a function type whose name the good test plugin already uses.
#include "core/plugin/plugin_api.hpp"

namespace {
class AlsoTwo final : public strand::TimeFunction {
 public:
  strand::TimeValue evaluate(double) const override { return {2.0, 0.0, 0.0}; }
};
void register_duplicate(strand::Registrar& r) {
  r.add(strand::FunctionType{"test_two", "a second f(t) = 2", {}, [](const strand::Params&, strand::BuildContext&) {
                               return std::unique_ptr<strand::TimeFunction>(new AlsoTwo);
                             }});
}
}  // namespace
STRAND_PLUGIN("test_duplicate", "0.1.0", register_duplicate)
