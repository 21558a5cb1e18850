// Parameter schemas: every kind of parameter error names the file, line, column and key
// and says what was expected. ParamBinder: a schema declared once, bound to the members it fills.
#include <gtest/gtest.h>

#include <optional>

#include "core/api/param_binder.hpp"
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

std::string error_with(const ParamSchema& schema, const std::string& yaml,
                       const std::vector<std::string>& overrides = {}) {
  try {
    ScenarioDocument doc = ScenarioDocument::load_string(yaml, "case.yaml");
    for (const auto& o : overrides) doc.apply_override(o);
    validate_params(schema, doc.root()["block"], "block", doc);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return error_with(sample_schema(), yaml, overrides);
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

// --- ParamBinder --------------------------------------------------------------------------

enum class Mass { consistent, lumped };

/// sample_schema()'s parameters as members; the initial values differ from the schema's
/// defaults so that a default that is not read shows.
struct Sample {
  double E = -1.0;
  double nu = -1.0;
  int count = -1;
  bool flag = true;
  Mass mass = Mass::lumped;
  std::optional<std::vector<double>> point;
  std::optional<std::string> tip;
};

ParamBinder<Sample> sample_binder() {
  ParamBinder<Sample> b;
  b.real("E", &Sample::E, "Young's modulus").positive();
  b.real("nu", &Sample::nu, "Poisson ratio").defaults_to(0.3).at_least(0.0).below(0.5);
  b.integer("count", &Sample::count, "a count").defaults_to(3L).at_least(1);
  b.boolean("flag", &Sample::flag, "a flag").defaults_to(false);
  b.choice("mass", &Sample::mass, {{"consistent", Mass::consistent}, {"lumped", Mass::lumped}}, "mass matrix")
      .defaults_to("consistent");
  b.real_list("point", &Sample::point, "a point").size(2);
  b.text("tip", &Sample::tip, "tip node");
  return b;
}

Params validated(const ParamSchema& schema, const std::string& yaml) {
  ScenarioDocument doc = ScenarioDocument::load_string(yaml, "case.yaml");
  return validate_params(schema, doc.root()["block"], "block", doc);
}

void expect_same_spec(const ParamSpec& a, const ParamSpec& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.doc, b.doc);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.required, b.required);
  EXPECT_EQ(a.default_value, b.default_value);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.min_exclusive, b.min_exclusive);
  EXPECT_EQ(a.max_exclusive, b.max_exclusive);
  EXPECT_EQ(a.choices, b.choices);
  EXPECT_EQ(a.object_kind, b.object_kind);
  EXPECT_EQ(a.list_size, b.list_size);
  EXPECT_EQ(a.expectation(), b.expectation());
}

TEST(ParamBinder, DeclaresTheSameSchemaAsParamSchema) {
  const ParamSchema bound = sample_binder().schema();
  const ParamSchema plain = sample_schema();
  ASSERT_EQ(bound.specs().size(), plain.specs().size());
  for (std::size_t i = 0; i < plain.specs().size(); ++i) expect_same_spec(bound.specs()[i], plain.specs()[i]);
}

TEST(ParamBinder, BoundSchemaReportsTheSameMessages) {
  for (const char* yaml : {"block:\n  E: 1\n  Ee: 2\n", "block:\n  nu: 0.1\n", "block: {E: -3}\n",
                           "block: {E: 1, nu: 0.5}\n", "block: {E: 1, count: 0}\n", "block: {E: 1, count: 2.5}\n",
                           "block: {E: 1, mass: heavy}\n", "block: {E: 1, point: [1, 2, 3]}\n",
                           "block: {E: .nan}\n"}) {
    const std::string message = error_of(yaml);
    EXPECT_FALSE(message.empty()) << yaml;
    EXPECT_EQ(error_with(sample_binder().schema(), yaml), message);
  }
}

TEST(ParamBinder, ReadFillsEveryKindAndTheDefaults) {
  const ParamBinder<Sample> b = sample_binder();
  const Sample given = b.read(validated(b.schema(), "block: {E: 2.5, nu: 0.25, count: 7, flag: true, mass: lumped, "
                                                     "point: [1, 2], tip: end}\n"));
  EXPECT_EQ(given.E, 2.5);
  EXPECT_EQ(given.nu, 0.25);
  EXPECT_EQ(given.count, 7);
  EXPECT_TRUE(given.flag);
  EXPECT_EQ(given.mass, Mass::lumped);
  EXPECT_EQ(given.point, (std::vector<double>{1, 2}));
  EXPECT_EQ(given.tip, "end");

  const Sample defaults = b.read(validated(b.schema(), "block: {E: 4}\n"));
  EXPECT_EQ(defaults.E, 4.0);
  EXPECT_EQ(defaults.nu, 0.3);
  EXPECT_EQ(defaults.count, 3);
  EXPECT_FALSE(defaults.flag);
  EXPECT_EQ(defaults.mass, Mass::consistent);
  EXPECT_FALSE(defaults.point.has_value());  // optional and absent: std::nullopt
  EXPECT_FALSE(defaults.tip.has_value());
}

TEST(ParamBinder, OptionalMembersAreOptionalParameters) {
  const ParamSchema s = sample_binder().schema();
  for (const char* name : {"point", "tip"}) {
    EXPECT_FALSE(s.find(name)->required) << name;
    EXPECT_FALSE(s.find(name)->default_value) << name;
  }
  EXPECT_TRUE(s.find("E")->required);
}

struct Newton {
  double tolerance = 0.0;
  long max_iterations = 0;
};

struct Solver {
  std::string label;
  std::string method;
  std::vector<std::string> tags;
  std::optional<double> limit;
  Newton newton;
};

ParamBinder<Newton> newton_binder() {
  ParamBinder<Newton> b;
  b.real("tolerance", &Newton::tolerance, "tolerance").defaults_to(1e-8).positive();
  b.integer("max_iterations", &Newton::max_iterations, "iterations").defaults_to(20L).at_least(1);
  return b;
}

ParamBinder<Solver> solver_binder() {
  ParamBinder<Solver> b;
  b.by_hand().text("node", "a node the factory resolves itself");
  b.text("label", &Solver::label, "label");
  b.choice("method", &Solver::method, {"direct", "iterative"}, "method").defaults_to("direct");
  b.include(&Solver::newton, newton_binder());
  b.text_list("tags", &Solver::tags, "tags");
  b.real("limit", &Solver::limit, "limit").at_most(10.0);
  return b;
}

TEST(ParamBinder, TextChoiceListsIncludedGroupsAndByHandKeys) {
  const ParamBinder<Solver> b = solver_binder();
  std::vector<std::string> order;
  for (const auto& spec : b.schema().specs()) order.push_back(spec.name);
  EXPECT_EQ(order, (std::vector<std::string>{"node", "label", "method", "tolerance", "max_iterations", "tags", "limit"}));

  const Params p = validated(b.schema(), "block: {node: n1, label: run, tolerance: 1e-6, tags: [a, b], limit: 2}\n");
  const Solver s = b.read(p);
  EXPECT_EQ(s.label, "run");
  EXPECT_EQ(s.method, "direct");
  EXPECT_EQ(s.newton.tolerance, 1e-6);
  EXPECT_EQ(s.newton.max_iterations, 20);
  EXPECT_EQ(s.tags, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.limit, 2.0);
  EXPECT_EQ(p.text("node"), "n1");  // declared, validated, and left to the factory

  EXPECT_EQ(error_with(b.schema(), "block: {node: n, label: x, tags: [a], limit: 11}\n"),
            "case.yaml:1:46 block.limit: must be <= 10 (got 11)");
}

TEST(ParamBinder, AKeyDeclaredTwiceIsRefused) {
  ParamBinder<Solver> b;
  b.real("tolerance", &Solver::limit, "clashes with the included group");
  EXPECT_THROW(b.include(&Solver::newton, newton_binder()), Error);
  EXPECT_THROW(b.text("tolerance", &Solver::label, "again"), Error);
}

TEST(ParamBinder, AnIntegerTooLargeForAnIntMemberIsAnErrorAtItsKey) {
  const ParamBinder<Sample> b = sample_binder();
  try {
    b.read(validated(b.schema(), "block: {E: 1, count: 3000000000}\n"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "case.yaml:1:22 block.count: expected an integer from -2147483648 to 2147483647 (got 3000000000)");
  }
}

TEST(ParamBinder, ParamsNotValidatedAgainstTheSchemaAreRefused) {
  const ParamBinder<Sample> b = sample_binder();
  EXPECT_THROW(b.read(Params("block", SourceLocation{})), Error);
}

}  // namespace
}  // namespace strand
