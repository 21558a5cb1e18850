// Parameter schemas: every kind of parameter error names the file, line, column and key
// and says what was expected.
#include <gtest/gtest.h>

#include "core/scenario/scenario_document.hpp"

namespace strand {
namespace {

ParamSchema sample_schema() {
  ParamSchema s;
  s.real("E", "Young's modulus").positive();
  s.real("nu", "Poisson ratio").defaults_to(0.3).at_least(0.0).below(0.5);
  s.integer("count", "a count").defaults_to(3L).at_least(1);
  s.boolean("flag", "a flag").defaults_to(false);
  s.choice("mass", {"consistent", "lumped"}, "mass matrix").defaults_to(std::string("consistent"));
  s.real_list("point", "a point").size(2).optional();
  s.text("tip", "tip node").optional();
  return s;
}

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    ScenarioDocument doc = ScenarioDocument::load_string(yaml, "case.yaml");
    for (const auto& o : overrides) doc.apply_override(o);
    validate_params(sample_schema(), doc.root()["block"], "block", doc);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Params, ValidBlockGetsValuesAndDefaults) {
  ScenarioDocument doc = ScenarioDocument::load_string("block: {E: 2.5, count: 7, point: [1, 2]}\n", "case.yaml");
  const Params p = validate_params(sample_schema(), doc.root()["block"], "block", doc);
  EXPECT_EQ(p.real("E"), 2.5);
  EXPECT_EQ(p.real("nu"), 0.3);
  EXPECT_EQ(p.integer("count"), 7);
  EXPECT_FALSE(p.boolean("flag"));
  EXPECT_EQ(p.text("mass"), "consistent");
  EXPECT_EQ(p.real_list("point"), (std::vector<double>{1, 2}));
  EXPECT_FALSE(p.has("tip"));
}

TEST(Params, UnknownKeyListsTheKnownOnes) {
  const std::string msg = error_of("block:\n  E: 1\n  Ee: 2\n");
  EXPECT_EQ(msg, "case.yaml:3:3 block.Ee: unknown key 'Ee'; expected one of: E, nu, count, flag, mass, point, tip");
}

TEST(Params, MissingRequiredKeySaysWhatItIs) {
  const std::string msg = error_of("block:\n  nu: 0.1\n");
  EXPECT_EQ(msg, "case.yaml:2:3 block: missing required key 'E' (Young's modulus; number > 0)");
}

TEST(Params, WrongTypeShowsTheValue) {
  EXPECT_EQ(error_of("block: {E: stiff}\n"), "case.yaml:1:12 block.E: expected number > 0 (got 'stiff')");
  EXPECT_EQ(error_of("block: {E: 1, count: 2.5}\n"), "case.yaml:1:22 block.count: expected integer >= 1 (got '2.5')");
  EXPECT_EQ(error_of("block: {E: 1, flag: maybe}\n"), "case.yaml:1:21 block.flag: expected boolean (got 'maybe')");
  EXPECT_EQ(error_of("block: {E: [1]}\n"), "case.yaml:1:12 block.E: expected number > 0 (got a list)");
}

TEST(Params, OutOfRangeSaysTheBound) {
  EXPECT_EQ(error_of("block: {E: -3}\n"), "case.yaml:1:12 block.E: must be > 0 (got -3)");
  EXPECT_EQ(error_of("block: {E: 1, nu: 0.5}\n"), "case.yaml:1:19 block.nu: must be >= 0 and < 0.5 (got 0.5)");
  EXPECT_EQ(error_of("block: {E: 1, count: 0}\n"), "case.yaml:1:22 block.count: must be >= 1 (got 0)");
}

TEST(Params, NonFiniteNumbersAreRejected) {
  EXPECT_EQ(error_of("block: {E: .nan}\n"), "case.yaml:1:12 block.E: must be a finite number (got '.nan')");
  EXPECT_EQ(error_of("block: {E: .inf}\n"), "case.yaml:1:12 block.E: must be a finite number (got '.inf')");
}

TEST(Params, ChoicesAndListsAreChecked) {
  EXPECT_EQ(error_of("block: {E: 1, mass: heavy}\n"),
            "case.yaml:1:21 block.mass: expected one of: consistent, lumped (got 'heavy')");
  EXPECT_EQ(error_of("block: {E: 1, point: [1, 2, 3]}\n"),
            "case.yaml:1:22 block.point: expected list of 2 numbers (got 3 entries)");
  EXPECT_EQ(error_of("block: {E: 1, point: [1, x]}\n"),
            "case.yaml:1:26 block.point[1]: expected list of 2 numbers (got 'x')");
}

TEST(Params, BlockMustBeAMap) {
  EXPECT_EQ(error_of("block: 3\n"), "case.yaml:1:8 block: expected a map of parameters (got '3')");
}

TEST(Params, OverridesAreValidatedAndLocatedAtTheSet) {
  EXPECT_EQ(error_of("block: {E: 1}\n", {"block.E=-1"}), "--set block.E=-1 block.E: must be > 0 (got -1)");
  EXPECT_EQ(error_of("block: {E: 1}\n", {"block.Eq=1"}),
            "--set block.Eq=1 block.Eq: unknown key 'Eq'; expected one of: E, nu, count, flag, mass, point, tip");
  EXPECT_EQ(error_of("block: {E: 1}\n", {"block.nu=0.2"}), "");
}

TEST(Params, MalformedOverridesAreRefused) {
  EXPECT_EQ(error_of("block: {E: 1}\n", {"block.E"}), "--set block.E: expected KEY=VALUE");
  EXPECT_EQ(error_of("block: {E: 1}\n", {"nope.E=1"}), "--set nope.E=1: no key 'nope' in the scenario (keys here: block)");
  EXPECT_NE(error_of("block: {E: 1}\n", {"block..E=1"}).find("malformed key"), std::string::npos);
  EXPECT_EQ(error_of("block: {E: 1}\n", {"block[0].E=1"}), "--set block[0].E=1: block is not a list");
}

TEST(Params, YamlSyntaxErrorsNameTheLine) {
  try {
    ScenarioDocument::load_string("a: 1\nb: [1, 2\n", "broken.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml:3:1 YAML syntax error"), std::string::npos) << e.what();
  }
}

TEST(Params, OverridesAddressListEntriesByIndexOrName) {
  ScenarioDocument doc = ScenarioDocument::load_string("items: [{name: a, k: 1}, {name: b, k: 2}]\n", "case.yaml");
  doc.apply_override("items[0].k=5");
  doc.apply_override("items.b.k=7");
  EXPECT_EQ(doc.root()["items"][0]["k"].as<double>(), 5.0);
  EXPECT_EQ(doc.root()["items"][1]["k"].as<double>(), 7.0);
  EXPECT_THROW(doc.apply_override("items.c.k=1"), Error);
  EXPECT_THROW(doc.apply_override("items[5].k=1"), Error);
}

}  // namespace
}  // namespace strand
