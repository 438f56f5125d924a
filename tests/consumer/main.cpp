// A program built against the installed package: mass properties of a scan, then a hand-over of it between two
// UR5e arms with Barrett hands, with the hands and robots the package installed.
#include <graspkit/graspkit.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const auto loaded = graspkit::io::read_mesh(argv[1]);
  const auto mass = graspkit::geometry::mass_properties(loaded.mesh);
  std::printf("volume %.17g\n", mass.volume);
  if (!(mass.volume > 0)) return 1;

  const graspkit::geometry::SurfaceQueries object(loaded.mesh);
  graspkit::grasp::RobotModel first = graspkit::grasp::load_robot("ur5e"), second = graspkit::grasp::load_robot("ur5e");
  first.base = graspkit::grasp::facing_base(first, object.bounds(), -1);
  second.base = graspkit::grasp::facing_base(second, object.bounds(), +1);
  graspkit::grasp::HandoverOptions options;
  options.planner.wrench = graspkit::grasp::default_wrench_options(loaded.mesh, mass.center_of_mass);
  const auto pair = graspkit::grasp::plan_handover(first, second, object, {}, options);
  std::printf("hand-over %s, epsilon %.4g and %.4g\n", pair.found ? "found" : "not found",
              pair.found ? pair.grasps[0].quality.epsilon : 0.0, pair.found ? pair.grasps[1].quality.epsilon : 0.0);
  return pair.found ? 0 : 1;
}
