// The candidates of Algorithm 1: ids and candidates are inverse numberings, frames approach along the six
// inertial axis directions from the centre of mass first, the sampling is the same for a seed, and each
// candidate's neighbours are the next turns, postures, standoffs and the nearest origins.
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_candidates.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace graspkit {
namespace {

using grasp::CandidateSpace;
using grasp::Vec3;

TEST(GraspCandidates, NumberingFramesAndDeterminism) {
  const geometry::SurfaceQueries object(testing::box(0.1, 0.06, 0.2));
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const CandidateSpace space(hand, target, 7, 6, {-0.5, 0.5});
  ASSERT_GT(space.size(), 0);
  EXPECT_EQ(space.size(), space.frames() * space.postures() * int(hand.standoffs.size()));
  EXPECT_EQ(space.directions(), 6) << "a box has no thin material to come along";
  EXPECT_EQ(space.rotations(), 6);
  for (int id = 0; id < space.size(); ++id) ASSERT_EQ(space.id(space[id]), id);
  // The six directions are ± each principal axis, and each starts at the centre of mass.
  for (int d = 0; d < 6; ++d) {
    const grasp::GraspFrame& f = space.frame(space.frame_index(d, 0, 0));
    EXPECT_TRUE(f.origin.isApprox(target.center_of_mass, 1e-12));
    EXPECT_NEAR(std::abs(f.approach.dot(target.frame.axes.col(d / 2))), 1.0, 1e-12);
    EXPECT_EQ(space.direction_and_turn(space.frame_index(d, 0, 3)), std::make_pair(d, 3));
  }
  // The turns start on the next inertial axis (a jaw closes across the object's thinnest width); the seed
  // moves the displaced origins.
  for (int d = 0; d < 6; ++d) {
    const grasp::GraspFrame& f = space.frame(space.frame_index(d, 0, 0));
    EXPECT_NEAR(std::abs(f.pose(f.origin).linear().col(0).dot(target.frame.axes.col((d / 2 + 1) % 3))), 1.0,
                1e-12);
  }
  const CandidateSpace again(hand, target, 7, 6, {-0.5, 0.5}), other(hand, target, 8, 6, {-0.5, 0.5});
  bool differs = false;
  for (int k = 0; k < space.frames(); ++k) {
    EXPECT_EQ(space.frame(k).origin, again.frame(k).origin);
    EXPECT_EQ(space.frame(k).turn, again.frame(k).turn);
    differs = differs || space.frame(k).origin != other.frame(k).origin;
  }
  EXPECT_TRUE(differs) << "the seed moves the displaced origins";
}

TEST(GraspCandidates, AlongTheSurfaceAtAimsOnThinMaterial) {
  // A hand on no arm comes along the surface at each aim on thin material (a cup's 1.5 mm wall and 2 mm
  // floor), towards the centre of mass and square to that, its turns starting across the surface; the
  // directions' other frames repeat the first direction's. On a solid (a box) and on an arm there are no
  // such directions.
  const geometry::SurfaceQueries cup(testing::thin_cup(48));
  const grasp::GraspTarget target = grasp::GraspTarget::of(cup);
  const grasp::HandModel hand = grasp::load_hand("gripper3");
  const CandidateSpace space(hand, target, 3, 8, {-0.5, 0.5});
  ASSERT_EQ(space.directions(), 8);
  const int origins = space.frames() / (space.directions() * space.rotations());
  for (const bool sideways : {false, true}) {
    int along = 0;
    for (int o = 0; o < origins; ++o)
      for (int r = 0; r < space.rotations(); ++r) {
        const grasp::GraspFrame &f = space.frame(space.frame_index(sideways ? 7 : 6, o, r)),
                                &first = space.frame(space.frame_index(0, o, r));
        ASSERT_EQ(f.origin, first.origin);
        if (f.approach == first.approach && f.reference == first.reference && f.turn == first.turn) continue;
        ++along;
        const geometry::ClosestPoint at = cup.closest(f.origin);
        ASSERT_LE(at.distance, 1e-12) << "an aim on the surface";
        const Vec3 normal = cup.normal(at.triangle), inward = target.center_of_mass - f.origin;
        EXPECT_NEAR(f.approach.dot(normal), 0, 1e-12);
        if (sideways)
          EXPECT_NEAR(f.approach.dot(inward), 0, 1e-12 * inward.norm());
        else
          EXPECT_GT(f.approach.dot(inward), 0);
        if (r == 0) {
          EXPECT_NEAR(f.pose(f.origin).linear().col(0).dot(normal), 1, 1e-12)
              << "turn 0 closes across the surface";
        }
      }
    EXPECT_GT(along, 0) << (sideways ? "sideways" : "inwards");
  }
  const geometry::SurfaceQueries box(testing::box(0.1, 0.06, 0.2));
  EXPECT_EQ(CandidateSpace(hand, grasp::GraspTarget::of(box), 3, 8, {-0.5, 0.5}).directions(), 6);
  const CandidateSpace on_arm(hand, target, 3, 8, {-0.5, 0.5}, {Vec3(0, 0, -1)});
  EXPECT_EQ(on_arm.directions(), 6 + 3) << "the inertial six and the arm's direction's three combs";
}

TEST(GraspCandidates, AimsSpreadOverThinMaterial) {
  // An articulated hand's few aims drawn where the area is can all miss a dinner plate's brim (its well and
  // slope hold 63% of the area: 4 miss it one time in six); the aims spread over the thin material do not,
  // for any seed, and lie apart. On a solid (a box) there are none of them.
  const geometry::SurfaceQueries plate(testing::dinner_plate(48));
  const grasp::GraspTarget target = grasp::GraspTarget::of(plate);
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const auto aims = [](const CandidateSpace& space, const geometry::SurfaceQueries& surface) {
    std::vector<Vec3> out;
    const int origins = space.frames() / (space.directions() * space.rotations());
    for (int o = 0; o < origins; ++o)
      if (const Vec3& p = space.frame(space.frame_index(0, o, 0)).origin;
          surface.closest(p).distance <= 1e-12)
        out.push_back(p);
    return out;
  };
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const std::vector<Vec3> on_plate = aims(CandidateSpace(hand, target, seed, 4, {-0.5, 0.5}), plate);
    EXPECT_GE(on_plate.size(), 4u + 4u) << "seed " << seed;
    int on_brim = 0;
    for (const Vec3& p : on_plate) on_brim += p.z() >= 0.016 - 1e-9 && std::hypot(p.x(), p.y()) >= 0.085;
    EXPECT_GE(on_brim, 2) << "seed " << seed;
    for (std::size_t a = 4; a < on_plate.size(); ++a)  // the spread ones, after the four drawn
      for (std::size_t b = 0; b < a; ++b)
        EXPECT_GT((on_plate[a] - on_plate[b]).norm(), 0.22 / 6) << "seed " << seed;
  }
  const geometry::SurfaceQueries box(testing::box(0.1, 0.06, 0.2));
  EXPECT_EQ(aims(CandidateSpace(hand, grasp::GraspTarget::of(box), 1, 4, {-0.5, 0.5}), box).size(), 4u);
}

TEST(GraspCandidates, NeighboursAreNearbyCandidates) {
  const geometry::SurfaceQueries object(testing::box(0.1, 0.06, 0.2));
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  const grasp::HandModel hand = grasp::load_hand("barrett");
  const CandidateSpace space(hand, target, 1, 8, {-0.5, 0.5});
  for (int id = 0; id < space.size(); id += 7) {
    const grasp::Candidate c = space[id];
    const auto [direction, turn] = space.direction_and_turn(c.frame);
    std::set<int> seen;
    for (int n : space.neighbours(id)) {
      ASSERT_GE(n, 0);
      ASSERT_LT(n, space.size());
      EXPECT_NE(n, id);
      EXPECT_TRUE(seen.insert(n).second) << "a neighbour twice";
      const grasp::Candidate m = space[n];
      // Same approach direction; at most one of turn, posture, standoff or origin changes.
      EXPECT_EQ(space.direction_and_turn(m.frame).first, direction);
      const int dturn = (space.direction_and_turn(m.frame).second - turn + 8) % 8;
      const int changes = (dturn != 0) + (m.posture != c.posture) + (m.standoff != c.standoff) +
                          (space.frame(m.frame).origin != space.frame(c.frame).origin);
      EXPECT_EQ(changes, 1);
      if (dturn != 0) {
        EXPECT_TRUE(dturn == 1 || dturn == 7) << "the next turn either way";
      }
    }
    EXPECT_GE(seen.size(), 2u);
  }
}

}  // namespace
}  // namespace graspkit
