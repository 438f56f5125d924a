// Length units of input files. graspkit works in metres (SPEC §3); files in other units are scaled at load.
#pragma once

#include <string>

namespace graspkit::io {

enum class Units { metres, centimetres, millimetres };

/// "m", "cm" or "mm"; throws graspkit::Error for anything else.
Units parse_units(const std::string& text);
/// Metres per unit.
double metres_per_unit(Units units);

}  // namespace graspkit::io
