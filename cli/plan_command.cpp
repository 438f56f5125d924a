#include "commands.h"
#include "options.h"

#include <graspkit/app/jobs.h>

#include <memory>

namespace graspkit::cli {

void add_plan_command(CLI::App& app) {
  struct Options : PlanJob {
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("plan", "plan grasps of one hand on an object (paper Algorithm 1)");
  add_mesh_input(*command, options->input, "object mesh (closed; repaired first when it is not)");
  auto* hand_option =
      command->add_option("--hand", options->hand,
                          "gripper3, barrett (the default), human, or a hand file: JSON, or URDF "
                          "(FILE.urdf, FILE.urdf#LINK for the subtree at LINK)");
  command
      ->add_option("--hand-scale", options->hand_scale,
                   "scale every length of the hand (human: hand length / 0.19 m)")
      ->capture_default_str();
  auto* robot_option =
      command->add_option("--robot", options->robot,
                          "plan for the hand on this arm: ur5e, panda, human or a robot file (JSON, "
                          "URDF), with :HAND for another hand than its own (the arm must reach each grasp)");
  robot_option->excludes(hand_option);
  command
      ->add_option("--base", options->base,
                   "where the robot stands: x,y,z,yaw (default: facing the object from -x)")
      ->needs(robot_option);
  command->add_option("--height", options->height, "body height of a human robot (m; default 1.75)")
      ->needs(robot_option);
  add_environment_options(*command, options->environment);
  add_description_options(*command, options->descriptions);
  add_search_options(*command, options->search, "grasps to report, best first");
  add_physics_options(*command, options->physics, true);
  command
      ->add_option("--robust", options->robust,
                   "robust quality of each grasp from N samples of hand pose (5 mm, 0.05 rad) and friction "
                   "(0.1) noise")
      ->check(CLI::Range(0, 100000));
  command->add_flag("--volume", options->volumes,
                    "also report each grasp's wrench-hull volume (the whole 6D hull)");
  command->add_option("--scene", options->scene,
                      "write the object, environment and posed hands (.obj, .glb, .ply, or .html: a page "
                      "that opens in a browser)");
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    std::string text;
    const json out = run_plan(*options, &text);
    print_result(out, options->json, text);
  });
}

}  // namespace graspkit::cli
