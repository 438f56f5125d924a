#include "test_paths.h"

#include <filesystem>

namespace graspkit::testing {

std::string temp_dir(const std::string& test_name) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspkit-test-" + test_name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace graspkit::testing
