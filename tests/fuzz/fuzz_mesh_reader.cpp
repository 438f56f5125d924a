// libFuzzer target: one native reader (GRASPKIT_FUZZ_FORMAT: obj, off, ply or stl) on arbitrary bytes. An
// error is an answer; a crash, a sanitizer report or a hang is a finding.
#include <graspkit/common/error.h>
#include <graspkit/io/mesh_reader.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto loaded = graspkit::io::parse_mesh(std::string_view(reinterpret_cast<const char*>(data), size),
                                                 GRASPKIT_FUZZ_FORMAT);
    for (const auto& t : loaded.mesh.triangles)  // what a reader returns is indexable
      for (std::int32_t v : t)
        if (v < 0 || std::size_t(v) >= loaded.mesh.vertices.size()) __builtin_trap();
  } catch (const graspkit::Error&) {
  }
  return 0;
}
