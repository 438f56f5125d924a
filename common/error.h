// The one exception type of graspkit: a failure with a reason a person can act on.
#pragma once

#include <stdexcept>
#include <string>

namespace graspkit {

/// Thrown for bad input (unreadable or invalid files, meshes a function cannot work on) and failed writes.
/// Expected outcomes of an algorithm (a grasp without force closure, a plane that misses the mesh) are
/// values, never exceptions.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspkit
