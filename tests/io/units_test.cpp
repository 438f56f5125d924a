// Length units: names, factors, and a file in millimetres read into metres.
#include <graspkit/common/error.h>
#include <graspkit/io/mesh_reader.h>
#include <graspkit/io/units.h>

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

using geometry::Vec3;
using io::parse_mesh;

TEST(Units, MillimetresAreScaledToMetres) {
  const std::string text = "v 0 0 0\nv 1000 0 0\nv 0 250 0\nf 1 2 3\n";
  const auto m = parse_mesh(text, "obj", {io::Units::millimetres, true}).mesh;
  EXPECT_EQ(m.vertices[1], Vec3(1, 0, 0));
  EXPECT_EQ(m.vertices[2], Vec3(0, 0.25, 0));
  EXPECT_THROW(io::parse_units("inch"), Error);
}

TEST(Units, NamesAndFactors) {
  EXPECT_EQ(io::parse_units("m"), io::Units::metres);
  EXPECT_EQ(io::parse_units("cm"), io::Units::centimetres);
  EXPECT_EQ(io::parse_units("mm"), io::Units::millimetres);
  EXPECT_EQ(io::metres_per_unit(io::Units::metres), 1.0);
  EXPECT_EQ(io::metres_per_unit(io::Units::centimetres), 0.01);
  EXPECT_EQ(io::metres_per_unit(io::Units::millimetres), 0.001);
  EXPECT_THROW(io::parse_units(""), Error);
  EXPECT_THROW(io::parse_units("M"), Error);
}

}  // namespace
}  // namespace graspkit::testing
