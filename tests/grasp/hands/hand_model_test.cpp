// A hand model's postures: the fingertip approach of a pinch is level with the tips, the open configuration
// is each finger open with the posture's values and mimics applied, a posture is found by name.
#include <graspkit/common/error.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

#include <gtest/gtest.h>

namespace graspkit {
namespace {

using geometry::Vec3;
using grasp::HandModel;

TEST(HandModel, FingertipApproachIsLevelWithTheTips) {
  for (const char* name : {"barrett", "human"}) {
    const HandModel hand = grasp::load_hand(name);
    int pinches = 0;
    for (const grasp::Posture& posture : hand.postures) {
      if (posture.name.rfind("pinch", 0) != 0) continue;
      ++pinches;
      const auto poses = hand.link_poses(grasp::Pose::Identity(), hand.open_configuration(posture));
      for (const grasp::Finger& f : hand.fingers) {
        if (!f.active) continue;
        const grasp::Link& tip = hand.links[f.links.back()];
        Vec3 end = tip.capsules.back().a.norm() > tip.capsules.back().b.norm() ? tip.capsules.back().a
                                                                               : tip.capsules.back().b;
        const Vec3 local = posture.approach.inverse() * (poses[f.links.back()] * end);
        EXPECT_NEAR(local.z(), 0, 1e-9) << name << " " << posture.name << " " << f.name;
        EXPECT_GT(posture.approach.linear().col(2).dot(hand.approach.linear().col(2)), 0.5)
            << "z still points away from the palm";
      }
    }
    EXPECT_GE(pinches, 2) << name;
  }
}

TEST(HandModel, OpenConfigurationAndPostureByName) {
  const HandModel hand = grasp::load_hand("barrett");
  for (const grasp::Posture& posture : hand.postures) {
    EXPECT_EQ(&hand.posture(posture.name), &posture);
    const std::vector<double> open = hand.open_configuration(posture);
    ASSERT_EQ(open.size(), hand.joints.size());
    for (const grasp::Finger& f : hand.fingers) {
      bool set_by_posture = false;
      for (const auto& [k, v] : posture.values) set_by_posture = set_by_posture || k == f.joint;
      if (!set_by_posture) {
        EXPECT_EQ(open[f.joint], f.open) << f.name;
      }
    }
    for (const auto& [k, v] : posture.values) EXPECT_EQ(open[k], v);
    for (std::size_t k = 0; k < hand.joints.size(); ++k) {
      const grasp::Joint& j = hand.joints[k];
      EXPECT_GE(open[k], j.lower - 1e-12) << j.name;
      EXPECT_LE(open[k], j.upper + 1e-12) << j.name;
    }
  }
  EXPECT_EQ(&hand.posture("no such posture"), &hand.postures.front());
}

}  // namespace
}  // namespace graspkit
