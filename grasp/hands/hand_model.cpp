#include "hand_model.h"

#include "../../common/error.h"

#include <algorithm>

namespace graspkit::grasp {

void HandModel::apply_mimics(const Posture& posture, std::vector<double>& values) const {
  KinematicTree::apply_mimics(values, posture.multipliers);
}

const Posture& HandModel::posture(const std::string& wanted) const {
  for (const Posture& p : postures)
    if (p.name == wanted) return p;
  if (postures.empty()) throw Error("hand " + name + " has no posture");
  return postures.front();
}

std::vector<double> HandModel::open_configuration(const Posture& posture) const {
  std::vector<double> values(joints.size(), 0.0);
  for (std::size_t k = 0; k < joints.size(); ++k)
    values[k] = std::clamp(0.0, joints[k].lower, joints[k].upper);
  for (const Finger& f : fingers) values[f.joint] = f.open;
  for (const auto& [k, v] : posture.values) values[k] = v;
  apply_mimics(posture, values);
  return values;
}

}  // namespace graspkit::grasp
