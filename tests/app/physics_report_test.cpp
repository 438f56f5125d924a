// What plan and handover report of the physics test: its options from the planner's friction, the object's
// body with the exact mass, the verdict and summary as JSON, scene files in their folder.
#include <graspkit/app/physics_report.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace graspkit::testing {
namespace {

TEST(PhysicsReport, OptionsBodyVerdictAndScenes) {
  app::PhysicsInput input{"report", 800, ""};
  EXPECT_TRUE(input.on());
  grasp::PlannerOptions planner;
  planner.wrench.mu = 0.6, planner.torsion = 0.004;
  const physics::PhysicsOptions options = input.options(planner);
  EXPECT_EQ(options.mu, 0.6);
  EXPECT_EQ(options.torsion, 0.004);
  EXPECT_EQ(options.density, 800);
  ParallelFor threads(2);
  const physics::ObjectBody body = app::physics_object(box(0.1, 0.1, 0.2), 800, threads);
  EXPECT_NEAR(body.mass, 800 * 0.002, 1e-12);
  EXPECT_EQ(body.parts.size(), 1u) << "a box is its own convex part";
  const app::json summary = app::physics_summary(body, options, 12.5);
  EXPECT_EQ(summary["engine"], physics::engine_version());
  EXPECT_EQ(summary["parts"], 1);
  EXPECT_EQ(summary["time_ms"], 12.5);

  physics::PhysicsVerdict verdict;
  verdict.held = false;
  verdict.trials.resize(6);
  verdict.trials[2].direction = Vec3(0, 1, 0), verdict.trials[2].displacement = 0.03;
  verdict.contacts_after_squeeze = 4;
  app::json v = app::verdict_json(verdict);
  EXPECT_EQ(v["held"], false);
  ASSERT_EQ(v["trials"].size(), 6u);
  EXPECT_EQ(v["trials"][2]["direction"], app::json({0.0, 1.0, 0.0}));
  EXPECT_EQ(v["trials"][2]["displacement"], 0.03);
  EXPECT_EQ(v["contacts_after_squeeze"], 4);
  EXPECT_FALSE(v.contains("diverged"));
  verdict.stable = false;
  EXPECT_EQ(app::verdict_json(verdict)["diverged"], true);

  // Pads are soft unless every contact is asked hard.
  const grasp::HandModel hand = grasp::load_hand(data_path("urdf/jaw_gripper.urdf"));
  planner.soft_contacts = grasp::PlannerOptions::SoftContacts::pads;
  EXPECT_EQ(app::soft_contacts(hand, planner), hand.pads);
  planner.soft_contacts = grasp::PlannerOptions::SoftContacts::none;
  EXPECT_FALSE(app::soft_contacts(hand, planner));

  const std::string dir = temp_dir("physics-report") + "/scenes/deeper";
  app::write_scene_file(dir, "grasp0.xml", "<mujoco/>");
  std::ifstream in(dir + "/grasp0.xml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "<mujoco/>");
}

}  // namespace
}  // namespace graspkit::testing
