// One candidate's verdict: a force-closure evaluation carries contacts on the surface whose ε a fresh wrench
// space reproduces and joints within their limits; a threshold no grasp can beat turns every force-closure
// candidate away before its hull is built; verdicts are the same whatever else was evaluated before.
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/planning/grasp_evaluator.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit {
namespace {

TEST(GraspEvaluator, ForceClosureVerdictsAreChecksOfTheirOwn) {
  const geometry::SurfaceQueries object(testing::cylinder(0.03, 0.15, 32));
  const grasp::GraspTarget target = grasp::GraspTarget::of(object);
  for (const char* name : {"barrett", "gripper3"}) {
    const grasp::HandModel hand = grasp::load_hand(name);
    const grasp::CandidateSpace space(hand, target, 1, 4, {0.3});
    grasp::PlannerOptions options;
    options.wrench = grasp::default_wrench_options(object.mesh(), target.center_of_mass);
    const grasp::Obstacles none;
    const grasp::GraspEvaluator evaluator(hand, target, space, none, options);
    grasp::GraspEvaluator::Workspace workspace;
    int closures = 0;
    for (int id = 0; id < space.size(); ++id) {
      const grasp::Evaluation e = evaluator.evaluate(id, std::nullopt, {}, workspace);
      if (e.verdict != grasp::Verdict::force_closure) continue;
      ++closures;
      std::vector<grasp::Contact> contacts;
      for (const grasp::FingerContact& c : e.grasp.contacts) {
        EXPECT_LE(object.closest(c.contact.position).distance, 1e-9) << name;
        contacts.push_back(c.contact);
      }
      EXPECT_NEAR(grasp::grasp_quality(contacts, options.wrench).epsilon, e.grasp.quality.epsilon, 1e-12);
      for (std::size_t k = 0; k < hand.joints.size(); ++k) {
        EXPECT_GE(e.grasp.joints[k], hand.joints[k].lower - 1e-9) << name;
        EXPECT_LE(e.grasp.joints[k], hand.joints[k].upper + 1e-9) << name;
      }
      // Asked again with a threshold above any ε: refused, and not as a force-closure grasp.
      const grasp::Evaluation high = evaluator.evaluate(id, 1e9, {}, workspace);
      EXPECT_TRUE(high.verdict == grasp::Verdict::pruned) << name << " " << int(high.verdict);
      // And alone, in a fresh workspace: the same grasp.
      grasp::GraspEvaluator::Workspace fresh;
      const grasp::Evaluation alone = evaluator.evaluate(id, std::nullopt, {}, fresh);
      EXPECT_EQ(alone.verdict, e.verdict);
      EXPECT_EQ(alone.grasp.quality.epsilon, e.grasp.quality.epsilon);
    }
    EXPECT_GT(closures, 0) << name << " grasps no candidate of a bottle-sized cylinder";
  }
}

}  // namespace
}  // namespace graspkit
