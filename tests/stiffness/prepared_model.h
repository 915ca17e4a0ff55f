#pragma once
// A kernel Model prepared from a robot and settings that must be valid (a failed test otherwise).

#include <gtest/gtest.h>

#include <stiffis/stiffness/kernel.h>

namespace stiffis::test {

inline stiffness::Model make_model(const kinematics::RobotModel& robot,
                                   const stiffness::Settings& settings = {}) {
  stiffness::Model model;
  const stiffness::ModelStatus status = stiffness::prepare_model(robot, settings, model);
  EXPECT_EQ(status.robot.error, kinematics::ModelError::kNone);
  EXPECT_TRUE(status.settings_valid);
  return model;
}

}  // namespace stiffis::test
