#include "commands.h"

#include <graspkit/app/export.h>

#include <memory>
#include <string>

namespace graspkit::cli {

void add_export_command(CLI::App& app) {
  struct Options {
    std::string plan;
    std::string h5;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "export", "a plan's grasps (plan --json, a batch's <k>.json) in the ACRONYM data set's HDF5 layout");
  command->add_option("plan", options->plan, "the JSON of plan --json or of a batch output")->required();
  command
      ->add_option(
          "--h5", options->h5,
          "HDF5 file to write: grasps/transforms (N,4,4) palm poses in the object's "
          "frame, grasps/qualities/epsilon (N), grasps/qualities/physics_held (N, 1 or 0, when the plan "
          "tested its grasps), grasps/joints (N,J), object/file, "
          "object/scale")
      ->required();
  command->callback([options] { export_h5(options->plan, options->h5); });
}

}  // namespace graspkit::cli
