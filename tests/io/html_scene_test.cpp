// The self-contained page of a scene: its data (groups, shared shapes once, grasps with their ε and contacts)
// in a JSON script a browser reads, and nothing in a title or a name that could end that script early.
#include <graspkit/io/scene_writer.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace graspkit::testing {
namespace {

// The JSON of the page's data script ("<\/" inside it is JSON's escape of "</").
nlohmann::json scene_data(const std::string& page) {
  const std::string open = "<script id=\"graspkit-scene\" type=\"application/json\">";
  const std::size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = page.find("</script>", a);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

TEST(HtmlScene, GroupsGraspsAndSharedShapes) {
  const TriangleMesh finger = box(0.01, 0.01, 0.05);
  io::SceneGroup first{"grasp0_finger", finger};
  first.shape = &finger;
  io::SceneGroup second{"grasp0_finger2", finger};
  second.shape = &finger;
  second.pose.translation() = Vec3(0, 0, 0.1);
  const std::vector<io::SceneGroup> groups{{"object", unit_cube()}, {"env0", box(2, 2, 0.1)}, first, second};
  io::SceneNotes notes{"a cube", {{"grasp 0", "grasp0_", 0.25, {{Vec3(1, 0.5, 0.5), Vec3(1, 0, 0)}}}}, 0.4};
  const nlohmann::json data = scene_data(io::html_scene(groups, notes));
  EXPECT_EQ(data["title"], "a cube");
  EXPECT_EQ(data["mu"], 0.4);
  ASSERT_EQ(data["grasps"].size(), 1u);
  EXPECT_EQ(data["grasps"][0]["epsilon"], 0.25);
  EXPECT_EQ(data["grasps"][0]["contacts"][0]["normal"], nlohmann::json({1.0, 0.0, 0.0}));
  ASSERT_EQ(data["groups"].size(), 4u);
  EXPECT_EQ(data["groups"][0]["kind"], "object");
  EXPECT_EQ(data["groups"][1]["kind"], "env");
  EXPECT_EQ(data["groups"][2]["kind"], "hand");
  EXPECT_EQ(data["groups"][2]["grasp"], 0);
  EXPECT_EQ(data["groups"][0]["grasp"], -1);
  // The finger's shape once, posed twice (column-major: the translation is elements 12-14).
  EXPECT_EQ(data["shapes"].size(), 3u);
  EXPECT_EQ(data["groups"][2]["shape"], data["groups"][3]["shape"]);
  EXPECT_EQ(data["groups"][3]["matrix"][14], 0.1);
}

TEST(HtmlScene, ATitleCannotCloseTheScript) {
  const std::string page = io::html_scene({{"object", unit_cube()}}, {"</script><b>x", {}, 0.5});
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_EQ(scene_data(page)["title"], "</script><b>x");
}

}  // namespace
}  // namespace graspkit::testing
