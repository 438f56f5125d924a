// libFuzzer target: a contacts file of arbitrary bytes, parsed and, where it parses, evaluated.
#include <graspkit/common/error.h>
#include <graspkit/grasp/wrench/contact_sets.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

// Sets of more wrenches than this (each contact's cone edges, and two for torsion) are parsed, not evaluated:
// a 6D hull's cost grows with the cube of its points (177 wrenches took 11 s under the sanitizers, 0.7 s
// without), and a slow input is not a bug. The library's own limit (kMaxWrenches, 3 to 6 s in a release
// build) is tested in wrench_space_test.cpp.
constexpr std::size_t kMaxFuzzedWrenches = 64;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspkit::grasp;
  try {
    const ContactSetDocument document = parse_contact_sets(
        std::string_view(reinterpret_cast<const char*>(data), size), WrenchSpaceOptions{}, false);
    WrenchSpaceEvaluator evaluator;
    for (const ContactSet& set : document.sets) {
      if (edge_wrench_count(set.contacts, set.options) > kMaxFuzzedWrenches) continue;
      try {
        evaluator.evaluate(set.contacts, set.options);
      } catch (const graspkit::Error&) {
      }
    }
  } catch (const graspkit::Error&) {
  }
  return 0;
}
