// A hand-over from the application layer: two grasps of two robots on two components of the object, both
// force closure together, the robots apart by the clearance asked.
#include <graspkit/app/jobs.h>
#include <graspkit/common/error.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(Handover, TwoRobotsOnTwoComponents) {
  app::HandoverJob job;
  job.mesh = translated(cylinder(0.03, 0.4, 48), Vec3(0, 0, 0.1));  // a bar, long enough for two hands
  job.robots = "ur5e,panda:barrett";
  job.search.threads = 1;
  const app::json out = app::run_handover(job);
  ASSERT_EQ(out["status"], "ok") << out.dump();
  ASSERT_EQ(out["grasps"].size(), 2u);
  EXPECT_NE(out["grasps"][0]["component"], out["grasps"][1]["component"]);
  EXPECT_EQ(out["pair"]["force_closure_both"], true);
  EXPECT_GE(out["pair"]["clearance"].get<double>(), job.clearance);
  EXPECT_EQ(out["robots"], app::json({"ur5e", "panda"}));
  job.robots = "ur5e";
  EXPECT_THROW(app::run_handover(job), Error);
}

}  // namespace
}  // namespace graspkit::testing
