#include "contact_sets.h"

#include "../../common/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace graspkit::grasp {
namespace {

using json = nlohmann::json;

double finite(const json& j, const std::string& what) {
  if (!j.is_number()) throw Error(what + " must be a number");
  const double value = j.get<double>();
  if (!std::isfinite(value)) throw Error(what + " is not finite");
  return value;
}

Vec3 vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw Error(what + " must be an array of three numbers");
  return {finite(j[0], what + "[0]"), finite(j[1], what + "[1]"), finite(j[2], what + "[2]")};
}

ContactSet parse_set(const json& j, const WrenchSpaceOptions& defaults, bool object_centre) {
  if (!j.is_object() || !j.contains("contacts") || !j["contacts"].is_array())
    throw Error("needs a \"contacts\" array");
  const json& list = j["contacts"];
  if (list.size() > kMaxWrenches / 3)
    throw Error(std::to_string(list.size()) + " contacts: a grasp has at most " +
                std::to_string(kMaxWrenches / 3));
  ContactSet set;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const json& c = list[k];
    const std::string what = "contact " + std::to_string(k);
    if (!c.is_object() || !c.contains("position") || !c.contains("normal"))
      throw Error(what + " needs a position and a normal");
    Contact contact{vec3(c["position"], what + ": position"), vec3(c["normal"], what + ": normal")};
    const std::string model =
        c.contains("model") && c["model"].is_string() ? c["model"].get<std::string>() : "hard";
    if (c.contains("model") && model != "hard" && model != "soft")
      throw Error(what + ": model must be \"hard\" or \"soft\"");
    if (model == "soft") {
      contact.torsion = c.contains("torsion") ? finite(c["torsion"], what + ": torsion") : kDefaultTorsion;
      if (!(contact.torsion > 0)) throw Error(what + ": a soft contact's torsion must be positive");
    }
    set.contacts.push_back(contact);
  }
  WrenchSpaceOptions& o = set.options;
  o = defaults;
  if (j.contains("mu")) o.mu = finite(j["mu"], "mu");
  if (j.contains("cone_edges")) {
    const double edges = finite(j["cone_edges"], "cone_edges");
    if (edges != std::floor(edges)) throw Error("cone_edges must be a whole number");
    o.cone_edges = int(std::clamp(edges, -1.0, 1e6));
  }
  if (j.contains("center")) {
    o.center = vec3(j["center"], "center");
  } else if (!object_centre && !set.contacts.empty()) {
    o.center.setZero();
    for (const Contact& c : set.contacts) o.center += c.position;
    o.center /= double(set.contacts.size());
  }
  if (j.contains("torque_scale")) {
    o.torque_scale = finite(j["torque_scale"], "torque_scale");
  } else if (!object_centre) {
    o.torque_scale = 0;
    for (const Contact& c : set.contacts)
      o.torque_scale = std::max(o.torque_scale, (c.position - o.center).norm());
    if (o.torque_scale == 0) o.torque_scale = 1;
  }
  return set;
}

}  // namespace

ContactSetDocument parse_contact_sets(std::string_view json_text, const WrenchSpaceOptions& defaults,
                                      bool object_centre) {
  json document;
  try {
    document = json::parse(json_text.begin(), json_text.end());
  } catch (const json::exception& e) {
    throw Error(std::string("not valid JSON (") + e.what() + ")");
  }
  ContactSetDocument out;
  out.is_list = document.is_array();
  const json items = out.is_list ? document : json::array({document});
  for (std::size_t i = 0; i < items.size(); ++i) {
    try {
      out.sets.push_back(parse_set(items[i], defaults, object_centre));
    } catch (const std::exception& e) {  // Error, or a json::exception from a type the checks did not foresee
      throw Error("grasp " + std::to_string(i) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace graspkit::grasp
