// Contact sets as files give them (`graspkit quality`, SPEC §7): JSON of one set or a list of sets, each its
// contacts and the options of its wrench space.
#pragma once

#include "wrench_space.h"

#include <string_view>
#include <vector>

namespace graspkit::grasp {

struct ContactSet {
  std::vector<Contact> contacts;
  WrenchSpaceOptions options;
};

struct ContactSetDocument {
  std::vector<ContactSet> sets;
  bool is_list = false;  // the document was a list of sets, not one
};

/// Parses {"contacts": [{"position": [x, y, z], "normal": [x, y, z], "model": "hard" | "soft", "torsion": γ},
/// ...], "mu", "cone_edges", "center", "torque_scale"}, or a list of such objects; what a set leaves out
/// comes from `defaults`. With `object_centre` false, a set without "center" is taken about its contacts'
/// centroid and one without "torque_scale" with the largest centre–contact distance (1 if that is 0). Checks
/// types and sizes (finite numbers, whole cone edges, at most kMaxWrenches / 3 contacts); the wrench space
/// checks the values. Throws graspkit::Error "grasp i: ...", or "not valid JSON (...)".
ContactSetDocument parse_contact_sets(std::string_view json_text, const WrenchSpaceOptions& defaults,
                                      bool object_centre);

}  // namespace graspkit::grasp
