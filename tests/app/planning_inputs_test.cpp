// The inputs a plan and a hand-over share: the search and wrench settings as the planner gets them, the hand
// options of the descriptions' folders, and the environment read as solids.
#include <graspkit/app/planning_inputs.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/io/mesh_writer.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(PlanningInputs, SearchAndDescriptionsAsThePlannerGetsThem) {
  app::SearchInput search;
  search.seed = 9, search.count = 4, search.mu = 0.7, search.cone_edges = 6, search.contact = "soft";
  search.patience = 12;
  ParallelFor pool(1);
  const TriangleMesh object = translated(unit_cube(), Vec3(2, 0, 0));
  const grasp::PlannerOptions p = search.planner(object, pool);
  EXPECT_EQ(p.seed, 9u);
  EXPECT_EQ(p.count, 4);
  EXPECT_EQ(p.patience, std::optional<std::size_t>(12));
  EXPECT_EQ(p.pool, &pool);
  EXPECT_EQ(p.wrench.mu, 0.7);
  EXPECT_EQ(p.wrench.cone_edges, 6);
  EXPECT_TRUE(p.wrench.center.isApprox(Vec3(2.5, 0.5, 0.5)));
  EXPECT_NEAR(p.wrench.torque_scale, std::sqrt(0.75), 1e-12);  // centre to corner
  EXPECT_EQ(p.soft_contacts, grasp::PlannerOptions::SoftContacts::all);
  search.exhaustive = true;
  EXPECT_EQ(search.planner(object, pool).patience, std::optional<std::size_t>(0));

  app::DescriptionInput descriptions{{"/a", "/b"}, "side.json"};
  const grasp::HandOptions hand = descriptions.hand(2.0);
  EXPECT_EQ(hand.scale, 2.0);
  EXPECT_EQ(hand.package_paths, (std::vector<std::string>{"/a", "/b"}));
  EXPECT_EQ(hand.config, "side.json");
}

TEST(PlanningInputs, TheEnvironmentIsReadAsSolidsAndDrawnAfterTheObject) {
  const std::string path = temp_dir("planning-inputs") + "/table.off";
  io::write_mesh(path, inverted(box(100, 100, 2)));  // in centimetres, inside out
  const app::EnvironmentInput input{{path}, "cm"};
  const std::vector<TriangleMesh> env = input.load();
  ASSERT_EQ(env.size(), 1u);
  EXPECT_NEAR(geometry::mass_properties(env[0]).volume, 0.02, 1e-12);
  const app::Environment environment(env);
  EXPECT_EQ(environment.obstacles.meshes.size(), 1u);
  const std::vector<io::SceneGroup> groups = app::object_and_environment(unit_cube(), env);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].name, "object");
  EXPECT_EQ(groups[1].name, "env0");
}

}  // namespace
}  // namespace graspkit::testing
