// What a grasp looks like in the answers: poses as rows, the base pose of "x,y,z,yaw", a planned grasp's
// JSON with its joints by name and contacts, and why candidates were rejected.
#include <graspkit/app/grasp_report.h>
#include <graspkit/common/error.h>
#include <graspkit/grasp/descriptions/hand_loading.h>

#include <gtest/gtest.h>

#include <cmath>

namespace graspkit::testing {
namespace {

using geometry::Vec3;

TEST(GraspReport, PosesAndBases) {
  const grasp::Pose base = app::parse_base("1,2,3,1.5707963267948966");
  EXPECT_TRUE(base.translation().isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE((base.linear() * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-15));
  const app::json rows = app::pose_json(base);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0][3], 1.0);
  EXPECT_EQ(rows[2][3], 3.0);
  EXPECT_EQ(rows[3], app::json({0.0, 0.0, 0.0, 1.0}));
  for (const char* bad : {"1,2,3", "1,2,3,x", "", "1,2,3,4,5", "nan,0,0,0"})
    EXPECT_THROW(app::parse_base(bad), Error) << bad;
}

TEST(GraspReport, AGraspAndItsRejections) {
  const grasp::HandModel hand = grasp::load_hand("barrett");
  grasp::PlannedGrasp g;
  g.quality = {grasp::GraspStatus::ok, true, 0.125, 0.5};
  g.joints = hand.open_configuration(hand.postures.front());
  g.posture = hand.postures.front().name;
  g.contacts = {{{Vec3(0.01, 0, 0.1), Vec3(-1, 0, 0)}, 0, hand.fingers[0].links.back(), false}};
  const app::json j = app::grasp_json(hand, g, true);
  EXPECT_EQ(j["volume"], 0.5);
  EXPECT_EQ(j["quality"], 0.125);
  EXPECT_EQ(j["force_closure"], true);
  EXPECT_EQ(j["posture"], g.posture);
  std::size_t moving = 0;
  for (const grasp::Joint& joint : hand.joints) moving += joint.type != grasp::JointType::fixed;
  EXPECT_EQ(j["joints"].size(), moving);
  EXPECT_EQ(j["joints"][hand.joints[hand.fingers[0].joint].name], g.joints[hand.fingers[0].joint]);
  ASSERT_EQ(j["contacts"].size(), 1u);
  EXPECT_EQ(j["contacts"][0]["finger"], hand.fingers[0].name);
  EXPECT_EQ(j["contacts"][0]["normal"], app::json({-1.0, 0.0, 0.0}));
  grasp::PlanStatistics s;
  s.candidates = 10, s.collision_rejects = 3, s.kinematic_rejects = 2, s.filtered = 1;
  const app::json r = app::rejected_json(s);
  EXPECT_EQ(r["collision"], 3);
  EXPECT_EQ(r["kinematics"], 2);
  EXPECT_EQ(r["physics"], 1);
}

}  // namespace
}  // namespace graspkit::testing
