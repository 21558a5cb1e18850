// docs/scenario-format.md against the loader: for each section of the doc, the keys of its
// table are exactly the keys the loader accepts there. The loader says which keys it accepts
// when it meets an unknown one ("unknown key 'K'; expected one of: A, B, C"), so a probe key
// is put into each section with --set and the list read from the error.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "output_test_support.hpp"

namespace strand {
namespace {

const char* kProbe = "zz_not_a_key";

// A scenario with every section, each list holding an entry.
std::string base_scenario() {
  const std::string obj = STRAND_SOURCE_DIR "/apps/scenarios/geometry/l_frame.obj";
  const std::string beam = "type: svq_beam2d, E: 100, G: 40, A: 1, I: 0.1, rho: 1";
  return "format_version: 1\ndescription: every section\nplugins: {}\nmodel:\n"
         "  nodes: [{name: hinge, x: -1, y: 0}]\n"
         "  element_sets:\n"
         "    - {name: beam, " + beam + ", line: {from: [0, 0], to: [1, 0], elements: 2}}\n"
         "    - {name: column, " + beam + ", geometry: {file: " + obj + ", group: column, element_size: 0.5}}\n"
         "initial_conditions: [{node: beam.end, dof: uy, v: 0.1}]\n"
         "constraints: [{type: fixed, node: beam.start}]\n"
         "loads: [{type: nodal_force, name: push, node: beam.end, dof: uy, value: 1}]\n"
         "integrator: {type: newmark}\n"
         "run: {t_end: 1, dt: 0.1, step_control: {}}\n"
         "output: {every: 1, probes: [{node: beam.end, dof: uy}], vtk: {every: 2}, geometry: {radius: 0.1}}\n"
         "checks: [{name: c, probe: beam.end.uy, expected: 0, abs_tolerance: 1}]\n"
         "modal_checks: [{mode: 1, expected_period: 1, rel_tolerance: 1}]\n"
         "sweep: {final: [beam.end.uy]}\n";
}

// Keys of each "### `section`" (or "### top level") table with a "| key |" header.
std::map<std::string, std::set<std::string>> documented_sections() {
  std::ifstream in(STRAND_SOURCE_DIR "/docs/scenario-format.md");
  std::map<std::string, std::set<std::string>> sections;
  std::string section, line;
  bool in_key_table = false;
  while (std::getline(in, line)) {
    if (line.rfind("### ", 0) == 0) {
      section = line.substr(4);
      if (section.size() > 2 && section.front() == '`') section = section.substr(1, section.size() - 2);
      sections[section];
      in_key_table = false;
    } else if (line.rfind("| key |", 0) == 0) {
      in_key_table = true;
    } else if (in_key_table && line.rfind("| `", 0) == 0) {
      const auto end = line.find('`', 3);
      sections[section].insert(line.substr(3, end - 3));
    } else if (line.rfind("|", 0) != 0) {
      in_key_table = false;
    }
  }
  return sections;
}

// The keys the loader accepts in a section (a doc heading such as model.element_sets[]).
std::set<std::string> accepted_keys(const std::string& section) {
  std::string path = section == "top level" ? "" : section;
  if (section == "model.element_sets[].geometry") path = "model.element_sets[1].geometry";  // set 1 has one
  for (std::size_t at; (at = path.find("[]")) != std::string::npos;) path.replace(at, 2, "[0]");
  const std::string assignment = (path.empty() ? "" : path + ".") + kProbe + "=1";
  std::string error;
  if (section == "controllers[]") {
    // The slewing scenario has a controller; the base scenario has none.
    try {
      ScenarioDocument doc = ScenarioDocument::load_file(STRAND_SOURCE_DIR "/apps/scenarios/slewing/closed_loop.yaml");
      doc.apply_override(assignment);
      build_scenario(std::move(doc), test::builtin_registry());
    } catch (const Error& e) {
      error = e.what();
    }
  } else {
    error = test::scenario_error(base_scenario(), {assignment});
  }
  const std::string marker = std::string("unknown ") + (path.empty() ? "top-level " : "") + "key '" + kProbe +
                             "'; expected one of: ";
  const auto at = error.find(marker);
  EXPECT_NE(at, std::string::npos) << section << ": " << error;
  std::set<std::string> keys;
  if (at == std::string::npos) return keys;
  std::stringstream list(error.substr(at + marker.size()));
  for (std::string key; std::getline(list, key, ',');) keys.insert(key.substr(key.find_first_not_of(' ')));
  return keys;
}

// Sections whose entries are plugin types: the loader also lists the type's own keys.
std::set<std::string> type_keys(const std::string& section) {
  const std::map<std::string, std::pair<std::string, std::string>> type_of = {
      {"model.element_sets[]", {kind::element, "svq_beam2d"}},
      {"constraints[]", {kind::constraint, "fixed"}},
      {"loads[]", {kind::load, "nodal_force"}},
      {"controllers[]", {kind::controller, "shadow_beam"}},
      {"integrator", {kind::integrator, "newmark"}}};
  std::set<std::string> keys;
  const auto it = type_of.find(section);
  if (it == type_of.end()) return keys;
  const ParamSchema* schema = test::builtin_registry().schema(it->second.first, it->second.second);
  EXPECT_NE(schema, nullptr);
  if (schema)
    for (const auto& spec : schema->specs()) keys.insert(spec.name);
  return keys;
}

TEST(ScenarioFormatDoc, DocumentsEverySectionOfTheLoader) {
  const auto sections = documented_sections();
  for (const char* expected :
       {"top level", "plugins", "model", "model.nodes[]", "model.element_sets[]", "model.element_sets[].line",
        "model.element_sets[].geometry", "initial_conditions[]", "constraints[]", "loads[]", "controllers[]",
        "integrator", "run", "run.step_control", "output", "output.probes[]", "output.vtk", "output.geometry",
        "checks[]", "modal_checks[]", "sweep"})
    EXPECT_TRUE(sections.count(expected)) << "docs/scenario-format.md has no section ### `" << expected << "`";
}

TEST(ScenarioFormatDoc, EachSectionListsExactlyTheKeysTheLoaderAccepts) {
  ASSERT_TRUE(test::scenario_error(base_scenario()).empty()) << test::scenario_error(base_scenario());
  for (const auto& [section, documented] : documented_sections()) {
    if (documented.empty()) continue;  // a heading without a key table
    std::set<std::string> accepted = accepted_keys(section);
    for (const auto& k : type_keys(section)) accepted.erase(k);
    for (const auto& k : documented)
      EXPECT_TRUE(accepted.count(k)) << section << ": the doc lists '" << k << "', which the loader does not accept";
    for (const auto& k : accepted)
      EXPECT_TRUE(documented.count(k)) << section << ": the loader accepts '" << k << "', which the doc does not list";
  }
}

}  // namespace
}  // namespace strand
