// Unit tests of the constraints plugin's kernel: `fixed` removes the listed DOFs (all of the
// node's by default) and `prescribed` hands one DOF its motion, through the BuildContext.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/constraints/constraints.hpp"
#include "core/api/error.hpp"
#include "sdk/testing.hpp"

namespace strand::constraints {
namespace {

class Ramp final : public TimeFunction {
 public:
  TimeValue evaluate(double t) const override { return {t, 1.0, 0.0}; }
};

/// Node "a" carries ux, uy, rz (DOFs 0, 1, 2), node "b" ux, uy (3, 4), node "empty" none.
/// Records what a constraint fixes and prescribes.
class Model final : public BuildContext {
 public:
  std::vector<DofId> fixed;
  std::vector<std::pair<DofId, const TimeFunction*>> prescribed;

  DofId dof(const Params& p, const std::string& key, const std::string& name) override {
    const auto it = ids_.find(p.text(key) + "." + name);
    if (it == ids_.end()) throw p.error(key, "node '" + p.text(key) + "' has no DOF " + name);
    return it->second;
  }
  std::vector<std::string> dof_names(const Params& p, const std::string& key) override {
    const std::string node = p.text(key);
    if (node == "a") return {"ux", "uy", "rz"};
    if (node == "b") return {"ux", "uy"};
    return {};
  }
  Eigen::Vector2d position(const Params&, const std::string&) override { return {0.0, 0.0}; }
  double element_set_mass(const Params&, const std::string&) override { return 0.0; }
  std::unique_ptr<TimeFunction> function(const Params&, const std::string&) override {
    return std::make_unique<Ramp>();
  }
  void fix(DofId dof) override { fixed.push_back(dof); }
  void prescribe(DofId dof, std::unique_ptr<TimeFunction> motion) override {
    prescribed.emplace_back(dof, motion.get());
    motions_.push_back(std::move(motion));
  }

 private:
  std::map<std::string, DofId> ids_{{"a.ux", 0}, {"a.uy", 1}, {"a.rz", 2}, {"b.ux", 3}, {"b.uy", 4}};
  std::vector<std::unique_ptr<TimeFunction>> motions_;
};

TEST(Fixed, RemovesEveryDofOfTheNodeByDefault) {
  Model model;
  fixed_type().apply(sdk::params_from_yaml(fixed_type().schema, "{node: a}"), model);
  EXPECT_EQ(model.fixed, (std::vector<DofId>{0, 1, 2}));
  EXPECT_TRUE(model.prescribed.empty());
}

TEST(Fixed, RemovesOnlyTheListedDofs) {
  Model model;
  fixed_type().apply(sdk::params_from_yaml(fixed_type().schema, "{node: a, dofs: [rz, ux]}"), model);
  EXPECT_EQ(model.fixed, (std::vector<DofId>{2, 0}));
}

TEST(Fixed, ANodeWithoutThatDofOrWithoutAnyIsAnError) {
  Model model;
  EXPECT_THROW(fixed_type().apply(sdk::params_from_yaml(fixed_type().schema, "{node: b, dofs: [rz]}"), model), Error);
  try {
    fixed_type().apply(sdk::params_from_yaml(fixed_type().schema, "{node: empty}"), model);
    FAIL() << "no error for a node without DOFs";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'empty' has no DOFs to fix"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(model.fixed.empty());
}

TEST(Prescribed, HandsTheDofItsMotion) {
  Model model;
  // The nested motion is validated against a built-in function type's schema.
  const auto options = sdk::SchemaCheckOptions::for_controller(sdk::schema_lookup(sdk::builtin_registry()));
  prescribed_type().apply(
      sdk::params_from_yaml(prescribed_type().schema, "{node: b, dof: uy, motion: {type: constant, value: 1}}", options),
      model);
  ASSERT_EQ(model.prescribed.size(), 1u);
  EXPECT_EQ(model.prescribed[0].first, 4);
  EXPECT_EQ(model.prescribed[0].second->evaluate(2.0).value, 2.0);
  EXPECT_TRUE(model.fixed.empty());
}

}  // namespace
}  // namespace strand::constraints
