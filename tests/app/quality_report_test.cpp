// `quality` from the application layer: ε from the part of the hull that decides the origin equals the whole
// hull's, the volume is the whole hull's, each with its own time; flat sets and bad values answer as the
// wrench space does.
#include <graspkit/app/quality_report.h>
#include <graspkit/common/error.h>

#include <gtest/gtest.h>

#include <cmath>

namespace graspkit::testing {
namespace {

using app::json;
using geometry::Vec3;

grasp::ContactSet on_a_sphere(const std::vector<Vec3>& directions) {
  grasp::ContactSet set;
  for (const Vec3& d : directions) set.contacts.push_back({0.05 * d.normalized(), d.normalized()});
  set.options.torque_scale = 0.05;
  return set;
}

TEST(QualityReport, EpsilonFromPartOfTheHullAndTheVolumeFromAllOfIt) {
  const grasp::ContactSet three = on_a_sphere({{1, 0, 0}, {-0.5, 0.866, 0.1}, {-0.5, -0.866, -0.1}});
  grasp::WrenchSpaceEvaluator evaluator;
  const json q = app::quality_json(three, evaluator);
  const grasp::GraspQuality whole = grasp::grasp_quality(three.contacts, three.options);
  ASSERT_TRUE(whole.force_closure);
  EXPECT_EQ(q["status"], "ok");
  EXPECT_EQ(q["force_closure"], true);
  EXPECT_EQ(q["epsilon"].get<double>(), whole.epsilon);
  EXPECT_EQ(q["volume"].get<double>(), whole.volume);
  EXPECT_GT(whole.volume, 0);
  EXPECT_GE(q["time_us"].get<double>(), 0);
  EXPECT_GE(q["volume_time_us"].get<double>(), 0);

  // Two opposite contacts span no 6D hull; all three touching one side hold nothing.
  const json flat = app::quality_json(on_a_sphere({{1, 0, 0}, {-1, 0, 0}}), evaluator);
  EXPECT_EQ(flat["status"], "degenerate");
  EXPECT_EQ(flat["volume"].get<double>(), 0);
  const json one_side = app::quality_json(on_a_sphere({{1, 0, 0}, {1, 0.2, 0}, {1, 0, 0.2}}), evaluator);
  EXPECT_EQ(one_side["force_closure"], false);
  EXPECT_EQ(one_side["epsilon"].get<double>(), 0);

  grasp::ContactSet bad = three;
  bad.options.torque_scale = 0;
  EXPECT_THROW(app::quality_json(bad, evaluator), Error);
}

}  // namespace
}  // namespace graspkit::testing
