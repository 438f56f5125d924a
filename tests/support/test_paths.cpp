#include "test_paths.h"

#include <unistd.h>
#include <filesystem>
#include <string>

namespace graspkit::testing {

std::string temp_dir(const std::string& test_name) {
  // The process id keeps tests that CTest runs in parallel out of each other's way.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("graspkit-test-" + std::to_string(::getpid()) + "-" + test_name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace graspkit::testing
