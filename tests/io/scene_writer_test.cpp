// Scene files: OBJ groups index their own vertices, glTF binaries start with their magic, an unknown
// extension is an error.
#include <graspkit/common/error.h>
#include <graspkit/io/scene_writer.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace graspkit::testing {
namespace {

TEST(SceneWriter, ObjGroupsAndGlbHeader) {
  const std::string dir = temp_dir("scene_writer");
  const std::vector<io::SceneGroup> groups{{"object", unit_cube()}, {"grasp0_palm", box(1, 2, 3)}};
  io::write_scene(dir + "/s.obj", groups);
  std::ifstream obj(dir + "/s.obj");
  std::stringstream text;
  text << obj.rdbuf();
  EXPECT_NE(text.str().find("o object\n"), std::string::npos);
  EXPECT_NE(text.str().find("o grasp0_palm\n"), std::string::npos);
  EXPECT_NE(text.str().find("f 9 "), std::string::npos)
      << "the second group's faces index past the first's vertices";
  io::write_scene(dir + "/s.glb", groups);
  std::ifstream glb(dir + "/s.glb", std::ios::binary);
  char magic[4];
  glb.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  EXPECT_THROW(io::write_scene(dir + "/s.xyz", groups), Error);
}

}  // namespace
}  // namespace graspkit::testing
