#include "commands.h"
#include "options.h"

#include <graspkit/app/hand_report.h>

#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/hands/hand_model.h>

#include <memory>
#include <sstream>

namespace graspkit::cli {

void add_hand_command(CLI::App& app) {
  struct Options {
    std::string hand;
    double scale = 1.0;
    DescriptionInput descriptions;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("hand", "what a hand is, as loaded and inferred (JSON hands, URDF hands)");
  command
      ->add_option("hand", options->hand,
                   "gripper3, barrett, human, a hand JSON file, FILE.urdf or FILE.urdf#LINK")
      ->required();
  command->add_option("--hand-scale", options->scale, "scale every length of a JSON hand")
      ->capture_default_str();
  add_description_options(*command, options->descriptions);
  command->add_flag("--json", options->json, "print the result as JSON");
  command->callback([options] {
    const grasp::HandModel hand = grasp::load_hand(options->hand, options->descriptions.hand(options->scale));
    print_result(hand_report(hand), options->json, format_hand_report(hand));
  });
}

}  // namespace graspkit::cli
