// libFuzzer harness for the scenario loader: any bytes are parsed as a scenario and built
// against the built-in plugins. Bad input must end in strand::Error, never in a crash, a
// hang, an abort or an unbounded allocation. Run: scripts/fuzz (bounded time, from the
// checked-in seed corpus tests/fuzz/corpus/scenario).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/plugin/plugin_loader.hpp"
#include "core/scenario/scenario.hpp"
#include "core/assembly/system.hpp"
#include "test_paths.hpp"

namespace {

strand::Registry& registry() {
  static strand::Registry r = [] {
    strand::Registry reg;
    strand::load_plugin_directory(reg, STRAND_PLUGIN_DIR);
    return reg;
  }();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    strand::Scenario scenario =
        strand::build_scenario(strand::ScenarioDocument::load_string(text, "fuzz.yaml"), registry());
    strand::System system(scenario.model, scenario.run.solver);
  } catch (const strand::Error&) {
    // The expected outcome for bad input.
  }
  return 0;
}
