// The fuzz targets' one helper: readers that take a path get the input as a file in a private directory.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace graspkit::fuzz {

inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    std::string d = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/graspkit-fuzz-" +
                    std::to_string(::getpid());
    ::mkdir(d.c_str(), 0700);
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

}  // namespace graspkit::fuzz
