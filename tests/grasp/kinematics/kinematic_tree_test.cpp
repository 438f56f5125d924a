// Kinematic trees: forward kinematics of a small chain against its closed form, mimic couplings, chains and
// the links a joint moves, and the Jacobian against finite differences of the forward kinematics.
#include <graspkit/grasp/kinematics/kinematic_tree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace graspkit {
namespace {

using grasp::Joint;
using grasp::JointType;
using grasp::KinematicTree;
using grasp::Pose;
using grasp::Vec3;

// base -(revolute z at 0.1 up)- upper -(prismatic x, 0.2 along x)- slider -(revolute y)- tip, and a second
// revolute joint from the base that mimics the first (2x + 0.1).
KinematicTree chain() {
  KinematicTree t;
  for (const char* name : {"base", "upper", "slider", "tip", "twin"}) {
    grasp::Link link;
    link.name = name;
    t.links.push_back(link);
  }
  const auto joint = [&](const char* name, int parent, int child, JointType type, Vec3 axis, Vec3 at) {
    Joint j;
    j.name = name, j.parent = parent, j.child = child, j.type = type, j.axis = axis;
    j.origin = Pose(Eigen::Translation3d(at));
    j.lower = -2, j.upper = 2;
    t.joints.push_back(j);
  };
  joint("turn", 0, 1, JointType::revolute, Vec3::UnitZ(), {0, 0, 0.1});
  joint("slide", 1, 2, JointType::prismatic, Vec3::UnitX(), {0.2, 0, 0});
  joint("bend", 2, 3, JointType::revolute, Vec3::UnitY(), {0.1, 0, 0});
  joint("follow", 0, 4, JointType::revolute, Vec3::UnitZ(), {0, 0.3, 0});
  t.joints.back().mimic = 0, t.joints.back().multiplier = 2, t.joints.back().offset = 0.1;
  return t;
}

TEST(KinematicTree, ForwardKinematicsOfAChainAndItsMimic) {
  const KinematicTree t = chain();
  std::vector<double> q{0.3, 0.05, -0.4, 0};
  t.apply_mimics(q);
  EXPECT_DOUBLE_EQ(q[3], 2 * 0.3 + 0.1);
  const std::vector<Pose> p = t.link_poses(Pose::Identity(), q);
  const Eigen::AngleAxisd turn(0.3, Vec3::UnitZ());
  // The slider's origin: 0.1 up, then 0.2 + 0.05 along the turned x; the tip 0.1 further along it.
  EXPECT_TRUE(p[2].translation().isApprox(Vec3(0, 0, 0.1) + turn * Vec3(0.25, 0, 0), 1e-15));
  EXPECT_TRUE(p[3].translation().isApprox(Vec3(0, 0, 0.1) + turn * Vec3(0.35, 0, 0), 1e-15));
  EXPECT_TRUE(
      p[3].linear().isApprox((turn * Eigen::AngleAxisd(-0.4, Vec3::UnitY())).toRotationMatrix(), 1e-15));
  EXPECT_TRUE(p[4].linear().isApprox(Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix(), 1e-15));
  // A root pose moves every link.
  const Pose root = Pose(Eigen::Translation3d(1, 2, 3));
  EXPECT_TRUE(t.link_poses(root, q)[3].translation().isApprox(p[3].translation() + Vec3(1, 2, 3), 1e-15));
}

TEST(KinematicTree, ChainsFollowersAndMovedLinks) {
  KinematicTree t = chain();
  EXPECT_EQ(t.chain_to(3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(t.chain_to(4), (std::vector<int>{3}));
  EXPECT_TRUE(t.follows(3, 0));
  EXPECT_FALSE(t.follows(0, 3));
  EXPECT_EQ(t.moved_links(2), (std::vector<int>{3}));
  EXPECT_EQ(t.link_index("slider"), 2);
  EXPECT_EQ(t.joint_index("bend"), 2);
  EXPECT_EQ(t.joint_index("nothing"), -1);
  EXPECT_EQ(t.mimic_cycle(), -1);
  t.joints[0].mimic = 3;  // turn follows follow, which follows turn
  EXPECT_GE(t.mimic_cycle(), 0);
}

TEST(KinematicTree, JacobianAgreesWithFiniteDifferences) {
  const KinematicTree t = chain();
  const std::vector<int> joints = t.chain_to(3);
  const Vec3 local(0.02, -0.01, 0.03);  // a point fixed in the tip
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q{u(random), 0.2 * u(random), u(random), 0};
    t.apply_mimics(q);
    const std::vector<Pose> p = t.link_poses(Pose::Identity(), q);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = t.jacobian(p, joints, p[3] * local);
    ASSERT_EQ(J.cols(), 3);
    constexpr double h = 1e-6;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> plus = q, minus = q;
      plus[joints[c]] += h, minus[joints[c]] -= h;
      const Pose a = t.link_poses(Pose::Identity(), plus)[3], b = t.link_poses(Pose::Identity(), minus)[3];
      const Vec3 velocity = (a * local - b * local) / (2 * h);
      const Eigen::AngleAxisd rotation(a.linear() * b.linear().transpose());
      const Vec3 angular = rotation.angle() * rotation.axis() / (2 * h);
      EXPECT_LT((J.col(c).head<3>() - velocity).norm(), 1e-8) << "joint " << c;
      EXPECT_LT((J.col(c).tail<3>() - angular).norm(), 1e-8) << "joint " << c;
    }
  }
}

}  // namespace
}  // namespace graspkit
