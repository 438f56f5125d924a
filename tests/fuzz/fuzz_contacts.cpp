// libFuzzer target: a contacts file of arbitrary bytes, parsed and, where it parses, evaluated.
#include <graspkit/common/error.h>
#include <graspkit/grasp/contact_sets.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspkit::grasp;
  try {
    const ContactSetDocument document =
        parse_contact_sets(std::string_view(reinterpret_cast<const char*>(data), size), WrenchSpaceOptions{}, false);
    WrenchSpaceEvaluator evaluator;
    for (const ContactSet& set : document.sets) {
      try {
        evaluator.evaluate(set.contacts, set.options);
      } catch (const graspkit::Error&) {
      }
    }
  } catch (const graspkit::Error&) {
  }
  return 0;
}
