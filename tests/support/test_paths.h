// Where the tests find their data and the built CLI (set by tests/CMakeLists.txt).
#pragma once

#include <string>

namespace graspkit::testing {

inline std::string data_path(const std::string& name) {
  return std::string(GRASPKIT_TEST_DATA_DIR) + "/" + name;
}

/// A fresh, empty directory for one test's files, private to this process.
std::string temp_dir(const std::string& test_name);

}  // namespace graspkit::testing
