// What `hand` tells of a hand: every link and joint by name, each finger's drive and closing sense, the
// postures, the span, and the same for people.
#include <graspkit/app/hand_report.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

#include "support/test_paths.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(HandReport, TheBarrettHand) {
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const app::json r = app::hand_report(hand);
  EXPECT_EQ(r["name"], hand.name);
  EXPECT_EQ(r["palm"], hand.links.front().name);
  EXPECT_EQ(r["links"].size(), hand.links.size());
  EXPECT_EQ(r["joints"].size(), hand.joints.size());
  ASSERT_EQ(r["fingers"].size(), hand.fingers.size());
  for (std::size_t f = 0; f < hand.fingers.size(); ++f) {
    const grasp::Finger& finger = hand.fingers[f];
    EXPECT_EQ(r["fingers"][f]["joint"], hand.joints[finger.joint].name);
    EXPECT_EQ(r["fingers"][f]["closing"], finger.closed >= finger.open ? 1 : -1);
  }
  EXPECT_EQ(r["postures"].size(), hand.postures.size());
  std::size_t spheres = 0;
  for (const grasp::Link& l : hand.links) spheres += l.spheres.size();
  EXPECT_EQ(r["collision_spheres"], spheres);
  const std::string text = app::format_hand_report(hand);
  for (const grasp::Finger& f : hand.fingers) EXPECT_NE(text.find("finger " + f.name), std::string::npos);
  for (const grasp::Posture& p : hand.postures) EXPECT_NE(text.find("posture " + p.name), std::string::npos);
}

TEST(HandReport, TheSpanIsTheWidestOpening) {
  // The fixture's jaws open to 5 cm each side; their boxes' centres are then 11 cm apart.
  const grasp::HandModel jaws = grasp::load_hand(data_path("urdf/jaw_gripper.urdf"));
  EXPECT_NEAR(app::hand_report(jaws)["span"].get<double>(), 0.11, 0.002);
  const grasp::HandModel gripper3 = grasp::load_hand("gripper3");
  EXPECT_EQ(app::hand_report(gripper3)["span"].get<double>(), gripper3.gripper3.max_opening);
  // The Barrett opens its fingers flat: far wider than the jaws.
  EXPECT_GT(app::hand_report(grasp::load_hand("barrett"))["span"].get<double>(), 0.25);
}

}  // namespace
}  // namespace graspkit::testing
