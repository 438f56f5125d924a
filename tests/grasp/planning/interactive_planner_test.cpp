// Components as grasp targets and the interactive planner (Algorithm 3), each answer checked independently:
// contacts on the object's own surface and in their component, robots apart, arms within their limits.
#include <graspkit/decomposition/inertial_decomposition.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/planning/interactive_planner.h>
#include <graspkit/grasp/robots/robot_reach.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit {
namespace {

using geometry::Vec3;

// A bar 0.4 m long and 3 cm in radius along z, lying 0.1 m above the origin (the robots' bases stand at z =
// 0).
geometry::TriangleMesh bar() {
  return testing::translated(testing::cylinder(0.03, 0.4, 48), Vec3(0, 0, 0.1));
}

bool inside(const std::vector<geometry::Plane>& region, const Vec3& p) {
  for (const geometry::Plane& plane : region)
    if (plane.normal.normalized().dot(p - plane.point) > 1e-12) return false;
  return true;
}

// Contacts of a grasp planned on one half of the bar lie on the bar's own surface — its side or its ends,
// never the cut's cap — inside that half, and no hand sphere enters the whole bar (the other half included).
TEST(ComponentTargets, ContactsOnTheObjectNeverOnTheCap) {
  const geometry::TriangleMesh mesh = bar();
  const geometry::SurfaceQueries object(mesh);
  const auto root = decomposition::whole_object(mesh);
  const auto [below, above] = decomposition::cut_in_two(root, 0);
  const grasp::HandModel hand = grasp::load_hand("barrett");
  grasp::PlannerOptions options;
  options.count = 5;
  options.wrench = grasp::default_wrench_options(mesh, root.mass.center_of_mass);
  for (const decomposition::Component* part : {&below, &above}) {
    ASSERT_EQ(part->region.size(), 1u);
    const grasp::PlanResult plan =
        grasp::plan_grasps(hand, grasp::GraspTarget::of_component(object, *part), {}, options);
    ASSERT_FALSE(plan.grasps.empty()) << part->path;
    for (const grasp::PlannedGrasp& g : plan.grasps) {
      for (const grasp::FingerContact& c : g.contacts) {
        const Vec3& p = c.contact.position;
        EXPECT_LE(object.closest(p).distance, 1e-9);
        EXPECT_TRUE(inside(part->region, p)) << part->path;
        const double radial = std::hypot(p.x(), p.y());
        const bool side = std::abs(radial - 0.03) < 2e-3,
                   end = std::abs(p.z() - 0.1) < 1e-9 || std::abs(p.z() - 0.5) < 1e-9;
        EXPECT_TRUE(side || end) << "a contact at radius " << radial << ", height " << p.z()
                                 << ": on the cap";
      }
      for (const grasp::Sphere& s : grasp::posed_spheres(hand, hand.link_poses(g.hand_pose, g.joints))) {
        EXPECT_GE(object.closest(s.center).distance - s.radius, -1e-3 - 1e-9);
        EXPECT_FALSE(object.contains(s.center));
      }
    }
  }
}

struct Pair {
  grasp::RobotModel first = grasp::load_robot("ur5e"), second = grasp::load_robot("ur5e");
  geometry::TriangleMesh mesh = bar();
  geometry::SurfaceQueries object{mesh};
  grasp::HandoverOptions options;
  Pair() {
    first.base = grasp::facing_base(first, object.bounds(), -1);
    second.base = grasp::facing_base(second, object.bounds(), 1);
    options.planner.wrench =
        grasp::default_wrench_options(mesh, geometry::mass_properties(mesh).center_of_mass);
  }
  grasp::HandoverResult plan() const { return grasp::plan_handover(first, second, object, {}, options); }
};

// The pair held at once: each grasp force closure on its own component, its arm within the limits with the
// hand rigidly on the flange, the two robots at least the clearance apart (their spheres, which stand at most
// 0.5 mm out of the capsules, tested pair by pair), and epsilon_both that of all the contacts together.
void expect_valid_pair(const Pair& pair, const grasp::HandoverResult& r) {
  ASSERT_TRUE(r.found);
  EXPECT_NE(r.component[0], r.component[1]);
  const grasp::RobotModel* robots[2] = {&pair.first, &pair.second};
  std::vector<grasp::Contact> all;
  std::vector<grasp::Sphere> spheres[2];
  for (int k = 0; k < 2; ++k) {
    const grasp::PlannedGrasp& g = r.grasps[k];
    const grasp::RobotModel& robot = *robots[k];
    EXPECT_TRUE(g.quality.force_closure);
    ASSERT_TRUE(g.arm);
    for (std::size_t v = 0; v < robot.variables.size(); ++v) {
      EXPECT_GE(g.arm->joints[v], robot.arm.joints[robot.variables[v]].lower);
      EXPECT_LE(g.arm->joints[v], robot.arm.joints[robot.variables[v]].upper);
    }
    const grasp::Pose flange = robot.flange_pose(g.arm->joints);
    EXPECT_LE((flange.matrix() - g.arm->flange.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(((flange * robot.mount).matrix() - g.hand_pose.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    for (const grasp::FingerContact& c : g.contacts) {
      EXPECT_TRUE(inside(r.components[r.component[k]].region, c.contact.position));
      EXPECT_LE(pair.object.closest(c.contact.position).distance, 1e-9);
      all.push_back(c.contact);
    }
    spheres[k] = grasp::PosedRobot(robot, *g.arm, g.joints).spheres();
  }
  EXPECT_GE(r.clearance, pair.options.clearance);
  double least = 1e9;
  for (const grasp::Sphere& a : spheres[0])
    for (const grasp::Sphere& b : spheres[1])
      least = std::min(least, (a.center - b.center).norm() - a.radius - b.radius);
  EXPECT_NEAR(r.clearance, least, 1e-12) << "the trees' clearance is not the spheres' least distance";
  EXPECT_NEAR(r.both.epsilon, grasp::grasp_quality(all, pair.options.planner.wrench).epsilon, 1e-12);
  EXPECT_GT(r.time_grasp_ms, 0);
}

TEST(InteractivePlanner, TwoArmsHandOverABar) {
  const Pair pair;
  const grasp::HandoverResult r = pair.plan();
  expect_valid_pair(pair, r);
  EXPECT_GE(r.tries, 1);
  EXPECT_GE(r.components.size(), 3u) << "the whole bar and at least one cut";
  EXPECT_TRUE(r.components.front().region.empty());
}

TEST(InteractivePlanner, CompleteStrategyPairsTheBestLeaves) {
  Pair pair;
  pair.options.strategy = grasp::HandoverStrategy::complete;
  pair.options.depth = 1;
  const grasp::HandoverResult r = pair.plan();
  expect_valid_pair(pair, r);
}

// Candidates are evaluated in parallel and taken in order: the same pair, pose for pose, for any thread
// count.
TEST(InteractivePlanner, SameAnswerForAnyThreadCount) {
  Pair pair;
  pair.options.planner.threads = 1;
  const grasp::HandoverResult one = pair.plan();
  pair.options.planner.threads = 3;
  const grasp::HandoverResult three = pair.plan();
  ASSERT_TRUE(one.found && three.found);
  EXPECT_EQ(one.tries, three.tries);
  EXPECT_EQ(one.statistics.candidates, three.statistics.candidates);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(one.component[k], three.component[k]);
    EXPECT_TRUE(one.grasps[k].hand_pose.isApprox(three.grasps[k].hand_pose, 0.0));
    EXPECT_EQ(one.grasps[k].joints, three.grasps[k].joints);
    EXPECT_EQ(one.grasps[k].arm->joints, three.grasps[k].arm->joints);
  }
}

// A robot that cannot reach the object: no pair, and the tries are counted.
TEST(InteractivePlanner, NoPairWhenARobotIsOutOfReach) {
  Pair pair;
  pair.second.base = grasp::base_pose(5, 0, 0, M_PI);
  pair.options.max_tries = 3;
  const grasp::HandoverResult r = pair.plan();
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.tries, 3);
}

}  // namespace
}  // namespace graspkit
