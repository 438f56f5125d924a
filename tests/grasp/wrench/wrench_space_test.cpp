// Force closure and ε: analytic cases, degenerate sets, and agreement with qhull on random grasps.
#include <graspkit/common/error.h>
#include <graspkit/grasp/wrench/wrench_space.h>

#include "support/qhull_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace graspkit::testing {
namespace {

using geometry::Vec3;
using grasp::Contact;
using grasp::grasp_quality;
using grasp::GraspStatus;
using grasp::WrenchSpaceOptions;

constexpr double kPi = 3.14159265358979323846;

WrenchSpaceOptions options(double mu = 0.5, int edges = 8, double rho = 1.0) {
  WrenchSpaceOptions o;
  o.mu = mu;
  o.cone_edges = edges;
  o.torque_scale = rho;
  return o;
}

// Contacts on the unit sphere at the given points, normals outward.
std::vector<Contact> on_sphere(const std::vector<Vec3>& directions) {
  std::vector<Contact> c;
  for (const Vec3& d : directions) c.push_back({d.normalized(), d.normalized()});
  return c;
}

TEST(WrenchSpace, ThreeContactsAtHundredTwentyDegreesOnASphere) {
  const auto contacts = on_sphere({{1, 0, 0},
                                   {std::cos(2 * kPi / 3), std::sin(2 * kPi / 3), 0},
                                   {std::cos(4 * kPi / 3), std::sin(4 * kPi / 3), 0}});
  const auto q = grasp_quality(contacts, options());
  EXPECT_EQ(q.status, GraspStatus::ok);
  EXPECT_TRUE(q.force_closure);
  const auto reference = qhull_epsilon(grasp::contact_wrenches(contacts, options()));
  EXPECT_EQ(reference.status, "ok");
  EXPECT_NEAR(q.epsilon, reference.epsilon, 1e-9 * reference.epsilon);
  EXPECT_NEAR(q.volume, reference.volume, 1e-9 * reference.volume);
  // Without friction, normals through the centre resist no torque at all.
  EXPECT_FALSE(grasp_quality(contacts, options(0.0)).force_closure);
}

TEST(WrenchSpace, FourContactsOnATetrahedronsFaces) {
  // Face centroids of a regular tetrahedron, normals outward: force closure even with little friction.
  const Vec3 corners[4] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  std::vector<Contact> contacts;
  for (int skip = 0; skip < 4; ++skip) {
    Vec3 centroid = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
      if (k != skip) centroid += corners[k] / 3;
    contacts.push_back({centroid, -corners[skip].normalized()});
  }
  for (double mu : {0.1, 0.5, 1.0}) {
    const auto q = grasp_quality(contacts, options(mu, 8, std::sqrt(3.0)));
    EXPECT_TRUE(q.force_closure) << mu;
    const auto reference = qhull_epsilon(grasp::contact_wrenches(contacts, options(mu, 8, std::sqrt(3.0))));
    EXPECT_NEAR(q.epsilon, reference.epsilon, 1e-9 * reference.epsilon) << mu;
  }
  // More friction can only help.
  EXPECT_LT(grasp_quality(contacts, options(0.1)).epsilon, grasp_quality(contacts, options(0.5)).epsilon);
}

TEST(WrenchSpace, TwoOppositeContactsAreDegenerateNotForceClosure) {
  // Torque about the line through the contacts is zero for every force: a flat (5D) set, which qhull's joggle
  // would call force closure.
  const std::vector<Contact> contacts = {{{0.05, 0, 0}, {1, 0, 0}}, {{-0.05, 0, 0}, {-1, 0, 0}}};
  const auto q = grasp_quality(contacts, options(1.0, 8, 0.05));
  EXPECT_EQ(q.status, GraspStatus::degenerate);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
}

TEST(WrenchSpace, ContactsOnALineAreDegenerate) {
  std::vector<Contact> contacts;
  for (int i = 0; i < 5; ++i) contacts.push_back({{0.01 * i - 0.02, 0, 0}, {0, i % 2 ? 1.0 : -1.0, 0.3 * i}});
  EXPECT_EQ(grasp_quality(contacts, options(0.8)).status, GraspStatus::degenerate);
}

TEST(WrenchSpace, FrictionlessFewContactsAreDegenerate) {
  // Each frictionless cone is a single wrench: six contacts give six points, never a 6D hull.
  const auto contacts = on_sphere({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0.3, 0.2, -1}});
  EXPECT_EQ(grasp_quality(contacts, options(0.0)).status, GraspStatus::degenerate);
}

TEST(WrenchSpace, DuplicatedContactsChangeNothing) {
  auto contacts = on_sphere({{1, 0.1, 0}, {-0.5, 0.9, 0.1}, {-0.5, -0.8, -0.2}});
  const auto once = grasp_quality(contacts, options());
  contacts.push_back(contacts[1]);
  contacts.push_back(contacts[0]);
  const auto twice = grasp_quality(contacts, options());
  EXPECT_EQ(once.status, twice.status);
  EXPECT_EQ(once.epsilon, twice.epsilon);
}

TEST(WrenchSpace, NoContactsAndBadInput) {
  EXPECT_EQ(grasp_quality({}, options()).status, GraspStatus::no_contacts);
  EXPECT_THROW(grasp_quality({{{0, 0, 0}, {0, 0, 0}}}, options()), Error);
  EXPECT_THROW(grasp_quality({{{0, 0, std::nan("")}, {0, 0, 1}}}, options()), Error);
  EXPECT_THROW(grasp_quality(on_sphere({{1, 0, 0}}), options(-1.0)), Error);
  EXPECT_THROW(grasp_quality(on_sphere({{1, 0, 0}}), options(0.5, 2)), Error);
  EXPECT_THROW(grasp_quality(on_sphere({{1, 0, 0}}), options(0.5, 8, 0.0)), Error);
  // More edge wrenches than an exact hull answers in seconds: refused, not left running.
  const std::vector<Contact> many(grasp::kMaxWrenches / 8 + 1, on_sphere({{1, 0, 0}})[0]);
  EXPECT_THROW(grasp_quality(many, options(0.5, 8)), Error);
  EXPECT_NO_THROW(grasp_quality({many.begin(), many.end() - 1}, options(0.5, 8)));
}

TEST(WrenchSpace, LInfinitySpaceContainsTheL1One) {
  const auto contacts = on_sphere({{1, 0.1, 0}, {-0.5, 0.9, 0.1}, {-0.5, -0.8, -0.2}});
  WrenchSpaceOptions linf = options(0.5, 6);
  linf.norm = grasp::WrenchNorm::linf;
  const auto l1 = grasp_quality(contacts, options(0.5, 6)), inf = grasp_quality(contacts, linf);
  ASSERT_TRUE(l1.force_closure);
  EXPECT_TRUE(inf.force_closure);
  EXPECT_GE(inf.epsilon, l1.epsilon);
  EXPECT_GT(inf.volume, l1.volume);
}

// Random grasps as the acceptance checks draw them: points on a box and a sphere, 2-6 contacts, μ from 0 to
// 1, 4-12 edges, some contacts duplicated. The verdict agrees with qhull's wherever qhull's is clear, and so
// does ε.
TEST(WrenchSpace, AgreesWithQhullOnRandomGrasps) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double mus[] = {0.0, 0.2, 0.3, 0.5, 0.8, 1.0};
  const int edges[] = {4, 6, 8, 12};
  grasp::WrenchSpaceEvaluator evaluator;
  int compared = 0, force_closure = 0, gave_up = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Contact> contacts;
    const int n = 2 + int(rng() % 5);
    for (int i = 0; i < n; ++i) {
      if (trial % 2) {  // a box 0.2 x 0.1 x 0.05: flat faces, shared normals
        const int face = int(rng() % 6), axis = face / 2;
        Vec3 p(0.1 * unit(rng), 0.05 * unit(rng), 0.025 * unit(rng)), normal = Vec3::Zero();
        p[axis] = (face % 2 ? 1 : -1) * Vec3(0.1, 0.05, 0.025)[axis];
        normal[axis] = face % 2 ? 1 : -1;
        contacts.push_back({p, normal});
      } else {
        const Vec3 d = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
        contacts.push_back({0.05 * d, d});
      }
    }
    if (trial % 7 == 0) contacts.push_back(contacts.front());
    WrenchSpaceOptions o = options(mus[rng() % 6], edges[rng() % 4], 0.12);
    const auto ours = evaluator.evaluate(contacts, o);
    // The hull steered to the origin and left unfinished decides exactly as the whole one.
    const auto steered = evaluator.evaluate(contacts, o, false);
    EXPECT_EQ(steered.status, ours.status) << "trial " << trial;
    EXPECT_NEAR(steered.epsilon, ours.epsilon, 1e-12 * ours.epsilon) << "trial " << trial;
    EXPECT_EQ(steered.volume, 0.0);
    if (steered.force_closure) {
      // ε bounds every direction's largest support from below, and the weakest facet's normal attains it.
      const std::vector<grasp::Wrench> weakest{evaluator.weakest_direction()};
      std::vector<grasp::Wrench> random_directions(16);
      for (auto& u : random_directions)
        u = grasp::Wrench::NullaryExpr([&] { return unit(rng); }).normalized();
      EXPECT_FALSE(evaluator.epsilon_at_most(contacts, o, random_directions, steered.epsilon * (1 - 1e-9)));
      EXPECT_FALSE(evaluator.epsilon_at_most(contacts, o, weakest, steered.epsilon * (1 - 1e-9)))
          << "trial " << trial;
      EXPECT_TRUE(evaluator.epsilon_at_most(contacts, o, weakest, steered.epsilon * (1 + 1e-9)))
          << "trial " << trial;
      // Giving up below a threshold: never for a grasp above it, and an answer, when it comes, is the whole
      // one.
      const auto above = evaluator.evaluate_above(contacts, o, steered.epsilon * (1 - 1e-6));
      ASSERT_TRUE(above.has_value()) << "trial " << trial;
      EXPECT_EQ(above->epsilon, steered.epsilon);
      const auto below = evaluator.evaluate_above(contacts, o, steered.epsilon * 1.5);
      if (below) {
        EXPECT_EQ(below->epsilon, steered.epsilon) << "trial " << trial;
      }
      gave_up += !below;
    }
    const auto reference = qhull_epsilon(grasp::contact_wrenches(contacts, o));
    if (reference.status == "ok" && reference.epsilon > 1e-9) {
      ++compared;
      ++force_closure;
      EXPECT_TRUE(ours.force_closure) << "trial " << trial;
      EXPECT_NEAR(ours.epsilon, reference.epsilon, 1e-9 * reference.epsilon) << "trial " << trial;
    } else if (reference.status != "ok") {
      ++compared;
      EXPECT_FALSE(ours.force_closure) << "trial " << trial;
    }
  }
  EXPECT_GT(compared, 250);
  EXPECT_GT(force_closure, 30);  // the sample must exercise both verdicts
  EXPECT_GT(gave_up, 10);        // and the early stop
}

}  // namespace
}  // namespace graspkit::testing
