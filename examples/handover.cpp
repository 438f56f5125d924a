// A hand-over (paper Algorithm 3): a UR5e with a Barrett hand and a person hold one object at once, each on
// its own component of the object's decomposition, the person's arm and hand kept clear of the robot's.
//   handover [MESH [UNITS]]   (without a mesh: a 5 cm thick bar 0.36 m long lying 0.1 m above the floor)
#include <graspkit/graspkit.h>

#include <cmath>
#include <cstdio>
#include <exception>

namespace {

graspkit::geometry::TriangleMesh bar() {
  graspkit::geometry::TriangleMesh mesh;
  const double r = 0.025, length = 0.36;
  const int segments = 32;
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * M_PI * k / segments;
      mesh.vertices.emplace_back(ring * length - length / 2, r * std::cos(a), 0.1 + r * std::sin(a));
    }
  const auto end0 = std::int32_t(mesh.vertices.size()), end1 = end0 + 1;
  mesh.vertices.emplace_back(-length / 2, 0, 0.1);
  mesh.vertices.emplace_back(length / 2, 0, 0.1);
  for (int k = 0; k < segments; ++k) {
    const std::int32_t a = k, b = (k + 1) % segments, c = a + segments, d = b + segments;
    mesh.triangles.push_back({a, b, d});
    mesh.triangles.push_back({a, d, c});
    mesh.triangles.push_back({end0, b, a});
    mesh.triangles.push_back({end1, c, d});
  }
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    namespace gk = graspkit;
    gk::io::ReadOptions read;
    if (argc > 2) read.units = gk::io::parse_units(argv[2]);
    const gk::geometry::TriangleMesh mesh = argc > 1 ? gk::io::read_mesh(argv[1], read).mesh : bar();
    const gk::geometry::SurfaceQueries object(mesh);

    gk::grasp::RobotModel robot = gk::grasp::load_robot("ur5e");  // its default hand: barrett
    gk::grasp::RobotModel person =
        gk::grasp::load_robot("human");  // the human hand, for a body height of 1.75 m
    robot.base = gk::grasp::facing_base(robot, object.bounds(), -1);
    person.base = gk::grasp::facing_base(person, object.bounds(), +1);

    gk::grasp::HandoverOptions options;
    options.planner.wrench =
        gk::grasp::default_wrench_options(mesh, gk::geometry::mass_properties(mesh).center_of_mass);
    const gk::grasp::HandoverResult pair = gk::grasp::plan_handover(robot, person, object, {}, options);
    if (!pair.found) {
      std::printf("no pair of grasps in %d tries\n", pair.tries);
      return 1;
    }
    const gk::grasp::RobotModel* robots[2] = {&robot, &person};
    for (int k = 0; k < 2; ++k)
      std::printf("%s on component %s: epsilon %.4f, %zu contacts\n", robots[k]->name.c_str(),
                  pair.components[pair.component[k]].path.c_str(), pair.grasps[k].quality.epsilon,
                  pair.grasps[k].contacts.size());
    std::printf("held by both: epsilon %.4f; the robots %.1f mm apart; %d tries, %.1f ms\n",
                pair.both.epsilon, 1000 * pair.clearance, pair.tries, pair.time_cut_ms + pair.time_grasp_ms);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handover: %s\n", e.what());
    return 2;
  }
}
