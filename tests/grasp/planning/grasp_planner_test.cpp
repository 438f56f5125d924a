// The planner (Algorithm 1): every returned grasp checked independently of the planner's filters, the same
// plan for a seed and any thread count.
#include <graspkit/common/error.h>
#include <graspkit/decomposition/inertial_decomposition.h>
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_planner.h>
#include <graspkit/io/scene_writer.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace graspkit {
namespace {

using geometry::Vec3;
using grasp::HandModel;

struct Planned {
  grasp::PlanResult result;
  grasp::WrenchSpaceOptions wrench;
};

Planned plan_on(const geometry::SurfaceQueries& object, const HandModel& hand,
                const grasp::Obstacles& obstacles, std::uint64_t seed = 1) {
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  grasp::PlannerOptions options;
  options.seed = seed;
  options.count = 5;
  options.rotations = 6;
  options.displacements = {-0.5, 0.3};
  options.wrench = grasp::default_wrench_options(object.mesh(), target.center_of_mass);
  return {grasp::plan_grasps(hand, target, obstacles, options), options.wrench};
}

// Every returned grasp checked independently of the planner's filters: force closure, ranked best first,
// contacts on the surface with unit normals, ε reproduced by a fresh evaluation, joints within their limits,
// and no posed sphere in the object beyond the tolerance or below the table top (z = 0) when there is a
// table.
void expect_valid_grasps(const geometry::SurfaceQueries& object, const HandModel& hand,
                         const Planned& planned, bool table) {
  const std::string& name = hand.name;
  double previous = 1e9;
  for (const grasp::PlannedGrasp& g : planned.result.grasps) {
    EXPECT_TRUE(g.quality.force_closure) << name;
    EXPECT_LE(g.quality.epsilon, previous) << name << ": ranked best first";
    previous = g.quality.epsilon;
    std::vector<grasp::Contact> contacts;
    for (const grasp::FingerContact& c : g.contacts) {
      EXPECT_LE(object.closest(c.contact.position).distance, 1e-9) << name;
      EXPECT_NEAR(c.contact.normal.norm(), 1.0, 1e-9);
      contacts.push_back(c.contact);
    }
    EXPECT_NEAR(grasp::grasp_quality(contacts, planned.wrench).epsilon, g.quality.epsilon, 1e-12) << name;
    for (std::size_t k = 0; k < hand.joints.size(); ++k) {
      EXPECT_GE(g.joints[k], hand.joints[k].lower - 1e-9) << name << " " << hand.joints[k].name;
      EXPECT_LE(g.joints[k], hand.joints[k].upper + 1e-9) << name << " " << hand.joints[k].name;
    }
    for (const grasp::Sphere& s : grasp::posed_spheres(hand, hand.link_poses(g.hand_pose, g.joints))) {
      EXPECT_GE(object.closest(s.center).distance - s.radius, -1e-3 - 1e-9) << name;
      EXPECT_FALSE(object.contains(s.center)) << name;
      if (table) {
        EXPECT_GE(s.center.z() - s.radius, -1e-9) << name << ": below the table top";
      }
    }
  }
}

geometry::TriangleMesh table_top() {
  return testing::translated(testing::box(0.8, 0.8, 0.02), Vec3(-0.4, -0.4, -0.02));
}

// A bottle-sized cylinder standing on a table, for every hand.
TEST(GraspPlanner, EveryHandGraspsACylinderOnATable) {
  const geometry::TriangleMesh cylinder = testing::cylinder(0.03, 0.16, 48);
  const geometry::SurfaceQueries object(cylinder);
  const geometry::SurfaceQueries table(table_top());
  grasp::Obstacles obstacles;
  obstacles.meshes.push_back(&table);
  for (const std::string& name : grasp::shipped_hands()) {
    const HandModel hand = grasp::load_hand(name);
    const Planned planned = plan_on(object, hand, obstacles);
    ASSERT_FALSE(planned.result.grasps.empty()) << name;
    EXPECT_GT(planned.result.statistics.candidates, planned.result.grasps.size());
    expect_valid_grasps(object, hand, planned, true);
  }
}

// A rod 3 cm thick lying on the table (a screwdriver's handle, the hammer's): the palm cannot reach round it,
// the articulated hands pinch it with pre-flexed fingertips that came down to the table.
TEST(GraspPlanner, PinchesPickALyingRodOffATable) {
  geometry::TriangleMesh rod = testing::cylinder(0.015, 0.2, 48);
  for (Vec3& v : rod.vertices)
    v = Vec3(v.z() - 0.1, v.y(), 0.015 - v.x());  // turned onto x, resting on z = 0
  const geometry::SurfaceQueries object(rod);
  const geometry::SurfaceQueries table(table_top());
  grasp::Obstacles obstacles;
  obstacles.meshes.push_back(&table);
  for (const char* name : {"barrett", "human"}) {
    const HandModel hand = grasp::load_hand(name);
    const grasp::GraspTarget target = grasp::GraspTarget::of(object);
    grasp::PlannerOptions options;
    options.count = 3;
    options.wrench = grasp::default_wrench_options(object.mesh(), target.center_of_mass);
    const Planned planned{grasp::plan_grasps(hand, target, obstacles, options), options.wrench};
    ASSERT_FALSE(planned.result.grasps.empty()) << name;
    for (const grasp::PlannedGrasp& g : planned.result.grasps)
      EXPECT_EQ(g.posture.rfind("pinch", 0), 0u) << name << ": " << g.posture;
    expect_valid_grasps(object, hand, planned, true);
  }
}

// A glass: its centre of mass lies in the hollow, yet the gripper takes it across the body (P1 on the outer
// wall).
TEST(GraspPlanner, Gripper3TakesAGlassAcrossItsBody) {
  const geometry::SurfaceQueries object(testing::glass(48, 8));
  const HandModel hand = grasp::load_hand("gripper3");
  const Planned planned = plan_on(object, hand, {});
  ASSERT_FALSE(planned.result.grasps.empty());
  expect_valid_grasps(object, hand, planned, false);
  for (const grasp::PlannedGrasp& g : planned.result.grasps)
    for (const grasp::FingerContact& c : g.contacts) {
      const Vec3 radial(c.contact.position.x(), c.contact.position.y(), 0);
      EXPECT_GT(c.contact.normal.dot(radial), 0) << "on the outer wall";
    }
}

// The open hand comes from afar until a link touches: it stops where some sphere touches the box (within the
// overshoot allowance of a quarter of the tolerance) and nothing is in the box a millimetre before; an
// obstacle above the box (a shelf) stops it first, exactly.
TEST(GraspPlanner, TheHandApproachesUntilItTouches) {
  const HandModel hand = grasp::load_hand("barrett");
  const geometry::SurfaceQueries box(
      testing::translated(testing::box(0.06, 0.06, 0.1), Vec3(-0.03, -0.03, 0)));
  const std::vector<double> open = hand.open_configuration(hand.postures.front());
  grasp::Pose start = grasp::Pose::Identity();
  start.linear() = Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix();  // palm facing down
  start.translation() = Vec3(0, 0, 1.0);
  const auto gaps = [&](double t, const grasp::CollisionWorld& world) {
    grasp::Pose at = start;
    at.translation() += Vec3(0, 0, -t);
    double object = 1e9, obstacle = 1e9;
    for (const grasp::Sphere& s : grasp::posed_spheres(hand, hand.link_poses(at, open))) {
      object = std::min(object, world.object->closest(s.center).distance - s.radius);
      obstacle = std::min(obstacle, world.obstacle_gap(s));
    }
    return std::make_pair(object, obstacle);
  };
  grasp::CollisionWorld world;
  world.object = &box;
  const auto t = grasp::approach_until_contact(hand, open, start, Vec3(0, 0, -1), 2.0, world);
  ASSERT_TRUE(t);
  EXPECT_LE(gaps(*t, world).first, 1e-6);
  EXPECT_GE(gaps(*t, world).first, -0.25 * world.object_tolerance - 1e-9);
  EXPECT_GT(gaps(*t - 1e-3, world).first, 0);
  EXPECT_FALSE(grasp::approach_until_contact(hand, open, start, Vec3(1, 0, 0), 2.0, world)) << "passes by";

  const geometry::SurfaceQueries shelf(
      testing::translated(testing::box(0.5, 0.5, 0.01), Vec3(-0.25, -0.25, 0.3)));
  world.obstacles.meshes.push_back(&shelf);
  const auto stopped = grasp::approach_until_contact(hand, open, start, Vec3(0, 0, -1), 2.0, world);
  ASSERT_TRUE(stopped);
  EXPECT_LT(*stopped, *t);
  EXPECT_NEAR(gaps(*stopped, world).second, 0, 1e-9);
}

TEST(GraspPlanner, DeterministicForASeed) {
  const geometry::TriangleMesh mesh = testing::box(0.05, 0.07, 0.12);
  const geometry::SurfaceQueries object(mesh);
  const HandModel hand = grasp::load_hand("gripper3");
  // (That another seed samples other frames is GraspCandidates.NumberingFramesAndDeterminism's: on a box the
  // best grasps come from frames no seed moves, at the centre of mass and along the surface.)
  const Planned a = plan_on(object, hand, {}, 7), b = plan_on(object, hand, {}, 7);
  ASSERT_FALSE(a.result.grasps.empty());
  ASSERT_EQ(a.result.grasps.size(), b.result.grasps.size());
  for (std::size_t i = 0; i < a.result.grasps.size(); ++i) {
    EXPECT_EQ(a.result.grasps[i].quality.epsilon, b.result.grasps[i].quality.epsilon);
    EXPECT_TRUE(a.result.grasps[i].hand_pose.isApprox(b.result.grasps[i].hand_pose, 0));
  }
}

// The patience stop: fewer candidates than the whole sampling, the same answer for the same seed, and every
// grasp it returns as good as the exhaustive plan's of the same rank or worse (it saw a subset).
TEST(GraspPlanner, PatienceStopsEarlyAndDeterministically) {
  const geometry::TriangleMesh mesh = testing::cylinder(0.035, 0.2, 64);
  const geometry::SurfaceQueries object(mesh);
  const HandModel hand = grasp::load_hand("gripper3");
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  grasp::PlannerOptions options;
  options.count = 3;
  options.wrench = grasp::default_wrench_options(mesh, target.center_of_mass);
  const grasp::PlanResult all = grasp::plan_grasps(hand, target, {}, options);
  options.patience = 50;
  const grasp::PlanResult a = grasp::plan_grasps(hand, target, {}, options);
  const grasp::PlanResult b = grasp::plan_grasps(hand, target, {}, options);
  ASSERT_EQ(a.grasps.size(), 3u);
  EXPECT_LT(a.statistics.candidates, all.statistics.candidates);
  EXPECT_EQ(a.statistics.candidates, b.statistics.candidates);
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_EQ(a.grasps[i].quality.epsilon, b.grasps[i].quality.epsilon);
    EXPECT_LE(a.grasps[i].quality.epsilon, all.grasps[i].quality.epsilon);
    EXPECT_EQ(a.grasps[i].quality.volume, 0) << "no whole hull unless asked";
  }
  options.volumes = true;
  const grasp::PlanResult c = grasp::plan_grasps(hand, target, {}, options);
  for (std::size_t i = 0; i < c.grasps.size(); ++i) {
    EXPECT_EQ(c.grasps[i].quality.epsilon, a.grasps[i].quality.epsilon)
        << "the steered hull's epsilon is the whole hull's";
    EXPECT_GT(c.grasps[i].quality.volume, 0);
  }
}

// Candidates are evaluated in parallel batches and taken in order: one thread or several, the same plan, pose
// for pose; a planner that let the threads race would rank or stop differently from run to run.
TEST(GraspPlanner, SamePlanForAnyThreadCount) {
  const geometry::SurfaceQueries object(testing::paper_bottle());
  const HandModel hand = grasp::load_hand("barrett");
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  grasp::PlannerOptions options;
  options.wrench = grasp::default_wrench_options(object.mesh(), target.center_of_mass);
  options.threads = 1;
  const grasp::PlanResult one = grasp::plan_grasps(hand, target, {}, options);
  options.threads = 3;
  const grasp::PlanResult three = grasp::plan_grasps(hand, target, {}, options);
  ASSERT_FALSE(one.grasps.empty());
  EXPECT_EQ(one.statistics.candidates, three.statistics.candidates);
  EXPECT_EQ(one.statistics.pruned, three.statistics.pruned);
  ASSERT_EQ(one.grasps.size(), three.grasps.size());
  for (std::size_t i = 0; i < one.grasps.size(); ++i) {
    EXPECT_EQ(one.grasps[i].quality.epsilon, three.grasps[i].quality.epsilon);
    EXPECT_TRUE(one.grasps[i].hand_pose.isApprox(three.grasps[i].hand_pose, 0.0));
    EXPECT_EQ(one.grasps[i].joints, three.grasps[i].joints);
  }
}

// Another hand's posed spheres are obstacles: the second plan keeps clear of the first grasp.
TEST(GraspPlanner, PlansAroundAnotherHand) {
  const geometry::TriangleMesh mesh = testing::cylinder(0.03, 0.3, 48);
  const geometry::SurfaceQueries object(mesh);
  const HandModel hand = grasp::load_hand("gripper3");
  const Planned first = plan_on(object, hand, {});
  ASSERT_FALSE(first.result.grasps.empty());
  const grasp::PlannedGrasp& g = first.result.grasps.front();
  grasp::Obstacles other;
  other.spheres = grasp::posed_spheres(hand, hand.link_poses(g.hand_pose, g.joints));
  const Planned second = plan_on(object, hand, other);
  ASSERT_FALSE(second.result.grasps.empty());
  for (const grasp::PlannedGrasp& h : second.result.grasps)
    for (const grasp::Sphere& s : grasp::posed_spheres(hand, hand.link_poses(h.hand_pose, h.joints)))
      for (const grasp::Sphere& o : other.spheres)
        ASSERT_GE((s.center - o.center).norm(), s.radius + o.radius - 1e-12);
}

// The way the interactive planner calls it: one hand on each part of a decomposed bar (frames from the part,
// collisions and contacts with the whole bar), the torque reference the whole bar's centre of mass, the
// second hand avoiding the first one's posed links.
TEST(GraspPlanner, TwoHandsOnTheTwoPartsOfADecomposition) {
  const geometry::TriangleMesh bar = testing::cylinder(0.03, 0.4, 48);
  const geometry::SurfaceQueries whole(bar);
  decomposition::DecompositionOptions split;
  split.depth = 1;
  const decomposition::Decomposition parts = decomposition::decompose(bar, split);
  const auto leaves = parts.leaves();
  ASSERT_EQ(leaves.size(), 2u);
  const HandModel hand = grasp::load_hand("barrett");
  grasp::PlannerOptions options;
  options.count = 3;
  options.wrench = grasp::default_wrench_options(bar, parts.nodes.front().mass.center_of_mass);
  grasp::Obstacles obstacles;
  for (const decomposition::Component* leaf : leaves) {
    const grasp::PlanResult plan =
        grasp::plan_grasps(hand, grasp::GraspTarget::of_component(whole, *leaf), obstacles, options);
    ASSERT_FALSE(plan.grasps.empty()) << leaf->path;
    const grasp::PlannedGrasp& g = plan.grasps.front();
    for (const grasp::FingerContact& c : g.contacts) {
      EXPECT_LE(whole.closest(c.contact.position).distance, 1e-9);
      for (const geometry::Plane& p : leaf->region)
        EXPECT_LE(p.normal.dot(c.contact.position - p.point), 0.0);
    }
    const auto spheres = grasp::posed_spheres(hand, hand.link_poses(g.hand_pose, g.joints));
    for (const grasp::Sphere& s : spheres)
      for (const grasp::Sphere& o : obstacles.spheres)
        ASSERT_GE((s.center - o.center).norm(), s.radius + o.radius - 1e-12);
    obstacles.add_spheres(spheres);
  }
}

TEST(GraspPlanner, ObjectWithoutVolumeIsAnError) {
  EXPECT_THROW(geometry::SurfaceQueries{geometry::TriangleMesh{}}, Error);
  const geometry::SurfaceQueries inverted(testing::inverted(testing::box(1, 1, 1)));
  EXPECT_THROW(grasp::GraspTarget::of(inverted), Error);
}

}  // namespace
}  // namespace graspkit
