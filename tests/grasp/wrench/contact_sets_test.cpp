// Contact sets as files give them: one set or a list, options from the set or the defaults, the centre and
// torque scale of a set that gives none, soft contacts, and every malformed set an error naming it.
#include <graspkit/common/error.h>
#include <graspkit/grasp/wrench/contact_sets.h>

#include <gtest/gtest.h>

#include <string>

namespace graspkit {
namespace {

using grasp::parse_contact_sets;
using grasp::Vec3;

constexpr const char* kTriangle =
    R"({"contacts": [{"position": [1, 0, 0], "normal": [-1, 0, 0]}, {"position": [-0.5, 0.866, 0],
        "normal": [0.5, -0.866, 0]}, {"position": [-0.5, -0.866, 0], "normal": [0.5, 0.866, 0]}]})";

TEST(ContactSets, OneSetTakesTheDefaultsAndItsContactsCentre) {
  grasp::WrenchSpaceOptions defaults;
  defaults.mu = 0.3, defaults.cone_edges = 6, defaults.center = Vec3(5, 5, 5), defaults.torque_scale = 9;
  const grasp::ContactSetDocument d = parse_contact_sets(kTriangle, defaults, false);
  EXPECT_FALSE(d.is_list);
  ASSERT_EQ(d.sets.size(), 1u);
  const grasp::ContactSet& s = d.sets[0];
  ASSERT_EQ(s.contacts.size(), 3u);
  EXPECT_EQ(s.contacts[1].position, Vec3(-0.5, 0.866, 0));
  EXPECT_FALSE(s.contacts[0].soft());
  EXPECT_EQ(s.options.mu, 0.3);
  EXPECT_EQ(s.options.cone_edges, 6);
  // No centre given and no object: the contacts' centroid, and the largest distance from it.
  EXPECT_LT(s.options.center.norm(), 1e-15);
  EXPECT_NEAR(s.options.torque_scale, 1.0, 1e-3);
  // With the object's centre, the defaults' centre and torque scale.
  const grasp::ContactSet o =
      parse_contact_sets(kTriangle, defaults, true).sets[0];  // a copy: the document is a temporary
  EXPECT_EQ(o.options.center, Vec3(5, 5, 5));
  EXPECT_EQ(o.options.torque_scale, 9);
}

TEST(ContactSets, AListWithItsOwnOptionsAndSoftContacts) {
  const std::string list = std::string("[") + kTriangle +
                           R"(, {"contacts": [{"position": [0, 0, 1], "normal": [0, 0, -1], "model": "soft",
                                 "torsion": 0.01}], "mu": 0.8, "cone_edges": 4, "center": [0, 0, 0.5],
                                 "torque_scale": 2}])";
  const grasp::ContactSetDocument d = parse_contact_sets(list, {}, false);
  EXPECT_TRUE(d.is_list);
  ASSERT_EQ(d.sets.size(), 2u);
  const grasp::ContactSet& s = d.sets[1];
  EXPECT_TRUE(s.contacts[0].soft());
  EXPECT_EQ(s.contacts[0].torsion, 0.01);
  EXPECT_EQ(s.options.mu, 0.8);
  EXPECT_EQ(s.options.cone_edges, 4);
  EXPECT_EQ(s.options.center, Vec3(0, 0, 0.5));
  EXPECT_EQ(s.options.torque_scale, 2);
}

TEST(ContactSets, MalformedSetsNameTheGrasp) {
  const char* bad[] = {
      "not json",
      R"({"contacts": 3})",
      R"({"contacts": [{"position": [1, 0], "normal": [1, 0, 0]}]})",
      R"({"contacts": [{"position": [1, 0, "x"], "normal": [1, 0, 0]}]})",
      R"([{"contacts": []}, {"contacts": [{"position": [0, 0, 0], "normal": [0, 0, 1]}], "cone_edges": 4.5}])",
  };
  for (const char* text : bad) EXPECT_THROW(parse_contact_sets(text, {}, false), Error) << text;
  try {
    parse_contact_sets(
        R"([{"contacts": []}, {"contacts": [{"position": [0, 0, 0], "normal": [0, 0, 1]}], "mu": "high"}])",
        {}, false);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("grasp 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspkit
