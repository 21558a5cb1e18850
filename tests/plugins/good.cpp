// A well-formed test plugin: one function type.
#include "core/plugin/plugin_api.hpp"

namespace {
class Two final : public strand::TimeFunction {
 public:
  strand::TimeValue evaluate(double) const override { return {2.0, 0.0, 0.0}; }
};
void register_good(strand::Registrar& r) {
  r.add(strand::FunctionType{"test_two", "f(t) = 2", {}, [](const strand::Params&, strand::BuildContext&) {
                               return std::unique_ptr<strand::TimeFunction>(new Two);
                             }});
}
}  // namespace
STRAND_PLUGIN("test_good", "0.1.0", register_good)
