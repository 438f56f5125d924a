// libFuzzer target: a hand (GRASPKIT_FUZZ_ROBOT 0), robot (1) or URDF hand (2) description file of arbitrary
// bytes. Every malformed file must be a graspkit::Error naming it.
#include "fuzz_files.h"

#include <graspkit/common/error.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/hands/hand_model.h>
#include <graspkit/grasp/robots/robot_model.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* name = GRASPKIT_FUZZ_ROBOT == 2 ? "hand.urdf"
                     : GRASPKIT_FUZZ_ROBOT    ? "robot.json"
                                              : "hand.json";
  const std::string path = graspkit::fuzz::write_input(name, data, size);
  try {
    if (GRASPKIT_FUZZ_ROBOT == 1)
      graspkit::grasp::load_robot(path);
    else
      graspkit::grasp::load_hand(path);
  } catch (const graspkit::Error&) {
  }
  return 0;
}
