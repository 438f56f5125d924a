// Robust quality (Dex-Net's, SPEC §15): without noise a grasp closes again to its own ε; with a hand far off
// it never holds; the samples are the same for any thread count.
#include <graspkit/common/parallel_for.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/grasp/planning/robust_quality.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

struct Planned {
  geometry::SurfaceQueries surface{cylinder(0.035, 0.16, 48)};
  grasp::HandModel hand;
  grasp::PlannerOptions options;
  grasp::PlanResult result;
  grasp::CollisionWorld world;
  explicit Planned(const std::string& name) : hand(grasp::load_hand(name)) {
    options.count = 2;
    options.threads = 1;
    options.wrench = grasp::default_wrench_options(surface.mesh(),
                                                   geometry::mass_properties(surface.mesh()).center_of_mass);
    result = grasp::plan_grasps(hand, grasp::GraspTarget::of(surface), {}, options);
    world.object = &surface;
  }
};

TEST(RobustQuality, WithoutNoiseAGraspClosesAgainToItsOwnEpsilon) {
  for (const std::string name : {"barrett", "gripper3"}) {
    const Planned p(name);
    ASSERT_FALSE(p.result.grasps.empty()) << name;
    grasp::RobustOptions quiet;
    quiet.samples = 4;
    quiet.translation = quiet.rotation = quiet.mu_sigma = 0;
    const grasp::RobustQuality q =
        grasp::robust_quality(p.hand, p.result.grasps[0], p.world, p.options, quiet);
    EXPECT_EQ(q.samples, 4);
    EXPECT_EQ(q.p_force_closure, 1.0) << name;
    EXPECT_NEAR(q.epsilon_mean, p.result.grasps[0].quality.epsilon, 1e-9) << name;
    EXPECT_NEAR(q.epsilon_p10, p.result.grasps[0].quality.epsilon, 1e-9) << name;
  }
}

TEST(RobustQuality, AHandPlacedFarOffNeverHolds) {
  const Planned p("barrett");
  ASSERT_FALSE(p.result.grasps.empty());
  grasp::RobustOptions lost;
  lost.samples = 8;
  lost.translation = 1.0;  // a metre off: the fingers close on air
  const grasp::RobustQuality q = grasp::robust_quality(p.hand, p.result.grasps[0], p.world, p.options, lost);
  EXPECT_LE(q.p_force_closure, 0.125);
  EXPECT_EQ(q.epsilon_p10, 0.0);
}

TEST(RobustQuality, TheSameSamplesForAnyThreadCount) {
  const Planned p("barrett");
  ASSERT_FALSE(p.result.grasps.empty());
  grasp::RobustOptions options;
  options.samples = 12;
  ParallelFor three(3);
  const grasp::RobustQuality one =
      grasp::robust_quality(p.hand, p.result.grasps[0], p.world, p.options, options, 5);
  const grasp::RobustQuality many =
      grasp::robust_quality(p.hand, p.result.grasps[0], p.world, p.options, options, 5, &three);
  EXPECT_EQ(one.p_force_closure, many.p_force_closure);
  EXPECT_EQ(one.epsilon_mean, many.epsilon_mean);
  EXPECT_GT(one.p_force_closure, 0);
  EXPECT_LT(one.epsilon_p10, p.result.grasps[0].quality.epsilon * (1 + 1e-9) + 1e-12);
}

}  // namespace
}  // namespace graspkit::testing
