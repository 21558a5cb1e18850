// The roller constraint: it fixes exactly the DOF across its track, through the BuildContext,
// and a node without that DOF is an error at its `node` key.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/api/build_context.hpp"
#include "core/api/error.hpp"
#include "roller.hpp"
#include "sdk/gtest.hpp"

namespace {

/// A model of two nodes with DOFs ux, uy, rz, numbered 0..5; records what is fixed.
class TwoNodes final : public strand::BuildContext {
 public:
  std::vector<strand::DofId> fixed;

  strand::DofId dof(const strand::Params& p, const std::string& node_key, const std::string& dof_name) override {
    const auto it = ids_.find(p.text(node_key) + "." + dof_name);
    if (it == ids_.end()) throw p.error(node_key, "node '" + p.text(node_key) + "' has no DOF " + dof_name);
    return it->second;
  }
  std::vector<std::string> dof_names(const strand::Params&, const std::string&) override { return {"ux", "uy", "rz"}; }
  Eigen::Vector2d position(const strand::Params&, const std::string&) override { return {0.0, 0.0}; }
  double element_set_mass(const strand::Params&, const std::string&) override { return 0.0; }
  std::unique_ptr<strand::TimeFunction> function(const strand::Params&, const std::string&) override { return nullptr; }
  void fix(strand::DofId dof) override { fixed.push_back(dof); }
  void prescribe(strand::DofId, std::unique_ptr<strand::TimeFunction>) override {
    throw std::logic_error("a roller prescribes nothing");
  }

 private:
  std::map<std::string, strand::DofId> ids_{{"a.ux", 0}, {"a.uy", 1}, {"a.rz", 2},
                                           {"b.ux", 3}, {"b.uy", 4}, {"b.rz", 5}};
};

strand::Params roller_params(const std::string& yaml) {
  return strand::sdk::params_from_yaml(example::roller_type().schema, yaml);
}

TEST(Roller, FixesTheDofAcrossItsTrackAndNothingElse) {
  TwoNodes model;
  example::roller_type().apply(roller_params("{node: b, across: ux}"), model);
  EXPECT_EQ(model.fixed, std::vector<strand::DofId>{3});
}

TEST(Roller, HorizontalTrackByDefault) {
  TwoNodes model;
  example::roller_type().apply(roller_params("{node: a}"), model);
  EXPECT_EQ(model.fixed, std::vector<strand::DofId>{1});
}

TEST(Roller, UnknownNodeIsAnErrorAtItsKey) {
  TwoNodes model;
  try {
    example::apply_roller(roller_params("{node: c}"), model);
    FAIL() << "no error for an unknown node";
  } catch (const strand::Error& e) {
    EXPECT_NE(std::string(e.what()).find("node: node 'c' has no DOF uy"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(model.fixed.empty());
}

TEST(Roller, SchemaRoundTrip) {
  EXPECT_CHECK_PASSES(strand::sdk::check_schema_round_trip(example::roller_type().schema, "{node: tip}"));
}

}  // namespace
