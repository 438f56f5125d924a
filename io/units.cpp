#include "units.h"

#include "../common/error.h"

namespace graspkit::io {

Units parse_units(const std::string& text) {
  if (text == "m") return Units::metres;
  if (text == "cm") return Units::centimetres;
  if (text == "mm") return Units::millimetres;
  throw Error("unknown units '" + text + "' (use m, cm or mm)");
}

double metres_per_unit(Units units) {
  switch (units) {
    case Units::centimetres:
      return 1e-2;
    case Units::millimetres:
      return 1e-3;
    default:
      return 1.0;
  }
}

}  // namespace graspkit::io
