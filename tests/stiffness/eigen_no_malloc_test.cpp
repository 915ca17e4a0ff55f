// Eigen's own runtime check: this binary compiles the kinematics and kernel sources with
// EIGEN_RUNTIME_NO_MALLOC and assertions on, so any dynamic allocation inside Eigen while
// set_is_malloc_allowed(false) aborts the test (independently of the counting allocator).

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>
#include "allocation_counter.h"
#include "random_postures.h"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be compiled with EIGEN_RUNTIME_NO_MALLOC"
#endif
#ifdef NDEBUG
#error "this test needs assertions (eigen_assert) enabled"
#endif

namespace stiffis::stiffness {
namespace {

TEST(EigenNoMalloc, TheCheckIsLive) {
  // Guard against a silently disabled check: a dynamic matrix must trip it.
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_DEATH(
      {
        Eigen::MatrixXd m(20, 20);
        m.setZero();
      },
      "");
  Eigen::internal::set_is_malloc_allowed(true);
}

TEST(EigenNoMalloc, ComputeOnEveryPresetWithCctAndCartesianStiffness) {
  for (const kinematics::RobotModel& robot : kinematics::ur_presets()) {
    Settings settings;
    settings.complementary_stiffness = true;
    Model model;
    ASSERT_TRUE(prepare_model(robot, settings, model).settings_valid);
    std::mt19937_64 rng(51);
    std::vector<JointVector> postures;
    for (int n = 0; n < 1000; ++n) postures.push_back(test::random_posture(robot, rng));
    postures.push_back(JointVector::Zero());
    Workspace ws;
    Output out;
    test::AllocationScope scope;
    Eigen::internal::set_is_malloc_allowed(false);
    for (const JointVector& q : postures) (void)compute(model, ws, q, out);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_EQ(ws.accepted, 1001u);
  }
}

TEST(EigenNoMalloc, ComputeWithLinkComplianceOnEveryLink) {
  std::mt19937_64 rng(53);
  for (bool cct : {false, true}) {
    kinematics::RobotModel robot = *kinematics::find_ur_preset("ur5e");
    test::add_random_link_compliance(robot, rng);
    for (std::size_t i = 0; i < 6; ++i) {  // and every link compliant, whatever the draw
      if (robot.links[i].kind != kinematics::LinkComplianceKind::kRigid) continue;
      robot.links[i].kind = kinematics::LinkComplianceKind::kBeam;
      robot.links[i].beam = kinematics::BeamSection{0.3, 1e8, 8e4, 1e5, 1e5};
    }
    Settings settings;
    settings.complementary_stiffness = cct;
    Model model;
    ASSERT_TRUE(prepare_model(robot, settings, model).settings_valid);
    ASSERT_EQ(model.links.compliant_mask, 0x3F);
    Workspace ws;
    Output out;
    test::AllocationScope scope;
    Eigen::internal::set_is_malloc_allowed(false);
    for (int n = 0; n < 500; ++n) (void)compute(model, ws, test::random_posture(robot, rng), out);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_EQ(ws.accepted, 500u);
  }
}

TEST(EigenNoMalloc, NonUrArmUsesTheLuDeterminantWithoutAllocating) {
  std::mt19937_64 rng(52);
  Model model;
  ASSERT_TRUE(prepare_model(test::random_arm(rng), Settings{}, model).settings_valid);
  Workspace ws;
  Output out;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int n = 0; n < 200; ++n)
    (void)compute(model, ws, test::random_posture(model.chain.model, rng), out);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_FALSE(out.singularity.closed_form);
}

}  // namespace
}  // namespace stiffis::stiffness
