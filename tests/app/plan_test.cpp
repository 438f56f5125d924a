// A plan from the application layer: the answer of `plan --json` for a mesh in memory, ranked force-closure
// grasps, the same for a seed and any thread count, and the text for people.
#include <graspkit/app/jobs.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(Plan, AnswerRankedGraspsTheSameForAnyThreadCount) {
  app::PlanJob job;
  job.mesh = cylinder(0.03, 0.15, 32);
  job.hand = "barrett";
  job.search.count = 3;
  job.search.threads = 1;
  std::string text;
  const app::json one = app::run_plan(job, &text);
  EXPECT_EQ(one["hand"], "barrett");
  ASSERT_FALSE(one["grasps"].empty());
  EXPECT_LE(one["grasps"].size(), 3u);
  double previous = 1e9;
  for (const app::json& g : one["grasps"]) {
    EXPECT_EQ(g["force_closure"], true);
    EXPECT_LE(g["quality"].get<double>(), previous);
    previous = g["quality"].get<double>();
  }
  EXPECT_GE(one["candidates"].get<int>(), one["force_closure_candidates"].get<int>());
  EXPECT_NE(text.find("force-closure grasps"), std::string::npos);
  job.search.threads = 2;
  const app::json two = app::run_plan(job);
  EXPECT_EQ(two["grasps"], one["grasps"]);
  EXPECT_EQ(two["candidates"], one["candidates"]);
}

}  // namespace
}  // namespace graspkit::testing
