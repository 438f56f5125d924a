// The physics test of a grasp (SPEC §15) in MuJoCo: a pinched box holds with friction and slips without it, a
// push from one side does not hold, the verdict is the same for any thread count, a filter keeps what holds.
#include <graspkit/common/parallel_for.h>
#include <graspkit/physics/grasp_physics.h>

#include "physics_test_hands.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

using physics::GraspPhysics;
using physics::PhysicsOptions;
using physics::PhysicsVerdict;

PhysicsVerdict pinched(double mu, double effort, bool both = true, ParallelFor* pool = nullptr) {
  const grasp::HandModel hand = pad_hand(effort, both);
  PhysicsOptions options;
  options.mu = mu;
  const GraspPhysics test(hand, cube_body(), options, false);
  return test.test(pinch(hand), pool);
}

TEST(GraspPhysics, APinchedBoxHoldsWithFriction) {
  // 0.108 kg: each load is 1.06 N; two 5 N pads with μ = 1 hold 10 N.
  const PhysicsVerdict v = pinched(1.0, 5);
  ASSERT_EQ(v.trials.size(), 6u);
  EXPECT_TRUE(v.stable);
  EXPECT_TRUE(v.held);
  EXPECT_GE(v.contacts_after_squeeze, 2);
  for (const physics::Trial& t : v.trials) {
    EXPECT_TRUE(t.held);
    EXPECT_LT(t.displacement, 0.005);
    EXPECT_LT(t.rotation, 5);
  }
}

TEST(GraspPhysics, APinchedBoxSlipsAlongThePadsWithoutFriction) {
  // μ = 0.05: the pads hold 0.5 N along themselves, less than the load; across them the jaws push back.
  const PhysicsVerdict v = pinched(0.05, 5);
  EXPECT_FALSE(v.held);
  for (int i = 0; i < 6; ++i) {
    const bool along_the_pads = i >= 2;  // ±y, ±z
    EXPECT_EQ(v.trials[i].held, !along_the_pads) << "trial " << i;
    if (along_the_pads) {
      EXPECT_GT(v.trials[i].displacement, 0.02);
    }
  }
}

TEST(GraspPhysics, FingersOnOneSideOnlyPushTheBoxAway) {
  const PhysicsVerdict v = pinched(1.0, 5, false);
  EXPECT_FALSE(v.held);
  int slipped = 0;
  for (const physics::Trial& t : v.trials) slipped += !t.held;
  EXPECT_GE(slipped, 1);
  EXPECT_FALSE(v.trials[1].held);  // pulled along −x, away from the only jaw
}

TEST(GraspPhysics, TheSameVerdictForAnyThreadCount) {
  ParallelFor three(3);
  const PhysicsVerdict one = pinched(0.3, 3), many = pinched(0.3, 3, true, &three);
  ASSERT_EQ(one.trials.size(), many.trials.size());
  for (std::size_t i = 0; i < one.trials.size(); ++i) {
    EXPECT_EQ(one.trials[i].displacement, many.trials[i].displacement);
    EXPECT_EQ(one.trials[i].rotation, many.trials[i].rotation);
    EXPECT_EQ(one.trials[i].held, many.trials[i].held);
  }
}

TEST(GraspPhysics, AsAFilterItKeepsWhatHolds) {
  const grasp::HandModel hand = pad_hand(5);
  PhysicsOptions slippery;
  slippery.mu = 0.05;
  const GraspPhysics holds(hand, cube_body(), {}, false), slips(hand, cube_body(), slippery, false);
  const grasp::GraspFilter& keep = holds;
  EXPECT_TRUE(keep.accept(pinch(hand)));
  EXPECT_FALSE(slips.accept(pinch(hand)));
  EXPECT_TRUE(holds.test(pinch(hand)).held);  // the filter's verdict, kept
}

TEST(GraspPhysics, TheEngineSaysItsVersion) { EXPECT_EQ(physics::engine_version().rfind("mujoco ", 0), 0u); }

}  // namespace
}  // namespace graspkit::testing
