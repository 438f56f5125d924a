#include "commands.h"
#include "options.h"

#include <graspkit/app/jobs.h>

#include <memory>

namespace graspkit::cli {

void add_handover_command(CLI::App& app) {
  struct Options : HandoverJob {
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "handover",
      "plan two grasps on two components of an object, one per robot, held at once (paper Algorithm 3)");
  add_mesh_input(*command, options->input, "object mesh (closed; repaired first when it is not)");
  command
      ->add_option(
          "--robots", options->robots,
          "the two robots, A[:HAND],B[:HAND]: ur5e, panda, human or robot files (default hands: barrett on "
          "the arms, the human hand on a person)")
      ->required();
  command->add_option(
      "--bases", options->bases,
      "where they stand: x,y,z,yaw;x,y,z,yaw (default: facing the object from -x and from +x)");
  command->add_option("--height", options->height, "body height of a human robot (m; default 1.75)");
  add_environment_options(*command, options->environment);
  add_description_options(*command, options->descriptions);
  add_search_options(*command, options->search,
                     "grasps each robot plans on a component before they are paired (default 3; patience "
                     "10)");
  command
      ->add_option(
          "--strategy", options->strategy,
          "stepwise: cut, plan robot 1, then robot 2 around it, deeper on failure; complete: decompose "
          "fully, plan both on every component, pair the best")
      ->check(CLI::IsMember({"stepwise", "complete"}))
      ->capture_default_str();
  command->add_option("--max-tries", options->max_tries, "pairings of components tried at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  command->add_option("--depth", options->depth, "levels of cuts at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 8));
  command->add_option("--clearance", options->clearance, "least distance between the two robots' links (m)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  add_physics_options(*command, options->physics, false);
  command->add_option("--scene", options->scene,
                      "write the object, environment and both robots (groups robot<r>_<link>; .obj, .glb, "
                      ".ply, or .html: a page)");
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    std::string text;
    const json out = run_handover(*options, &text);
    print_result(out, options->json, text);
  });
}

}  // namespace graspkit::cli
