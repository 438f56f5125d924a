// The lower-cased extension of a file name, which picks the format for every reader and writer.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>

namespace graspkit::io::detail {

/// "mesh.OBJ" -> "obj"; "" when the last path component has no dot.
inline std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace graspkit::io::detail
