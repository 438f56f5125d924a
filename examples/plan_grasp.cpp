// Plans Barrett grasps of a mesh (paper Algorithm 1) and prints the best ones.
//   plan_grasp [MESH [UNITS]]   (without a mesh: a 6 cm by 16 cm cylinder made here)
#include <graspkit/graspkit.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

namespace {

// A closed cylinder of radius r and height h about the z axis, standing on z = 0.
graspkit::geometry::TriangleMesh cylinder(double r, double h, int segments) {
  graspkit::geometry::TriangleMesh mesh;
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * M_PI * k / segments;
      mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), ring * h);
    }
  const auto bottom = std::int32_t(mesh.vertices.size()), top = bottom + 1;
  mesh.vertices.emplace_back(0, 0, 0);
  mesh.vertices.emplace_back(0, 0, h);
  for (int k = 0; k < segments; ++k) {
    const std::int32_t a = k, b = (k + 1) % segments, c = a + segments, d = b + segments;
    mesh.triangles.push_back({a, b, d});
    mesh.triangles.push_back({a, d, c});
    mesh.triangles.push_back({bottom, b, a});
    mesh.triangles.push_back({top, c, d});
  }
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    namespace gk = graspkit;
    gk::io::ReadOptions read;
    if (argc > 2) read.units = gk::io::parse_units(argv[2]);
    const gk::geometry::TriangleMesh mesh =
        argc > 1 ? gk::io::read_mesh(argv[1], read).mesh : cylinder(0.03, 0.16, 48);
    const gk::geometry::MassProperties mass = gk::geometry::mass_properties(mesh);

    const gk::geometry::SurfaceQueries object(mesh);
    const gk::grasp::HandModel hand = gk::grasp::load_hand("barrett");
    gk::grasp::PlannerOptions options;
    options.count = 3;
    options.wrench = gk::grasp::default_wrench_options(mesh, mass.center_of_mass);
    const gk::grasp::PlanResult plan =
        gk::grasp::plan_grasps(hand, gk::grasp::GraspTarget::of(object), {}, options);

    std::printf("%zu force-closure grasps from %zu candidates\n", plan.grasps.size(),
                plan.statistics.candidates);
    for (const gk::grasp::PlannedGrasp& g : plan.grasps) {
      const gk::geometry::Vec3 p = g.hand_pose.translation();
      std::printf("  epsilon %.4f, %zu contacts, %s, palm at (%.3f, %.3f, %.3f)\n", g.quality.epsilon,
                  g.contacts.size(), g.posture.c_str(), p.x(), p.y(), p.z());
    }
    return plan.grasps.empty() ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan_grasp: %s\n", e.what());
    return 2;
  }
}
