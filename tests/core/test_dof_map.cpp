// DofMap: free DOFs numbered in order, fixed DOFs eliminated.
#include <gtest/gtest.h>

#include "core/api/error.hpp"
#include "core/model/model.hpp"

namespace strand {
namespace {

TEST(DofMap, NumbersFreeDofsAndEliminatesFixedOnes) {
  Model m;
  const int a = m.add_node("a", {0, 0});
  const int b = m.add_node("b", {1, 0});
  const DofId ax = m.dof(a, "ux"), ay = m.dof(a, "uy"), bx = m.dof(b, "ux"), br = m.dof(b, "rz");
  EXPECT_EQ(m.dof(a, "ux"), ax);  // asking again returns the same DOF
  m.fixed[ay] = true;
  m.fixed[bx] = true;
  const DofMap map(m);
  EXPECT_EQ(map.dof_count(), 4);
  EXPECT_EQ(map.equation_count(), 2);
  EXPECT_EQ(map.equation(ax), 0);
  EXPECT_EQ(map.equation(ay), -1);
  EXPECT_EQ(map.equation(bx), -1);
  EXPECT_EQ(map.equation(br), 1);
  EXPECT_EQ(map.dof(1), br);
  EXPECT_EQ(m.describe_dof(br), "b.rz");
}

TEST(DofMap, AliasesResolveToTheSameNode) {
  Model m;
  const int a = m.add_node("beam.0", {0, 0});
  m.add_alias("beam.start", a);
  EXPECT_EQ(m.find_node("beam.start"), a);
  EXPECT_THROW(m.add_node("beam.start", {1, 1}), Error);
  EXPECT_FALSE(m.find_node("beam.end").has_value());
}

}  // namespace
}  // namespace strand
