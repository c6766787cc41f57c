// Unit systems: conversion factors against their definitions (inch = 0.0254 m, lbf = 4.4482216152605 N).
#include <gtest/gtest.h>

#include "core/units.hpp"

// File-local names, also in the tests' unity batches (tests/CMakeLists.txt).
namespace {
namespace FEATHERFOLD_TEST_FILE {

using namespace ff;

TEST(Units, InchPoundSecondFactors) {
  const auto* u = find_unit_system("in-lbf-s");
  ASSERT_NE(u, nullptr);
  EXPECT_DOUBLE_EQ(u->to_si(1.0, dim::length), 0.0254);
  EXPECT_DOUBLE_EQ(u->to_si(1.0, dim::force), 4.4482216152605);
  // EI: lbf*in^2 -> N*m^2
  EXPECT_NEAR(u->to_si(1.0, dim::bending_stiffness), 4.4482216152605 * 0.0254 * 0.0254, 1e-15);
  // mass: 1 lbf*s^2/in = 4.4482216152605/0.0254 kg = 175.1268 kg
  EXPECT_NEAR(u->to_si(1.0, dim::mass), 175.126835, 1e-5);
}

TEST(Units, SlugIsMassUnitOfFootPoundSecond) {
  const auto* u = find_unit_system("ft-lbf-s");
  ASSERT_NE(u, nullptr);
  // 1 slug = 14.5939 kg (lbf / (ft/s^2))
  EXPECT_NEAR(u->to_si(1.0, dim::mass), 14.593903, 1e-5);
  EXPECT_EQ(u->label(dim::mass), "slug");
}

TEST(Units, LabelsCarryDimensions) {
  const auto& si = unit_system_si();
  EXPECT_EQ(si.label(dim::mass_per_length), "kg/m");
  EXPECT_EQ(si.label(dim::bending_stiffness), "N*m^2");
  const auto* u = find_unit_system("in-lbf-s");
  EXPECT_EQ(u->label(dim::bending_stiffness), "lbf*in^2");
  EXPECT_EQ(u->label(dim::linear_spring), "lbf/in");
  EXPECT_EQ(find_unit_system("furlongs"), nullptr);
}

}  // namespace FEATHERFOLD_TEST_FILE
}  // namespace
