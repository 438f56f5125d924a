// libFuzzer target: read_mesh on a file of arbitrary bytes, named by the first byte with one of the
// extensions graspkit leaves to assimp (or none, or a native one): format sniffing and the assimp import in
// its child process. A crash of assimp is an error of the file; a crash here is a finding.
#include "fuzz_files.h"

#include <graspkit/common/error.h>
#include <graspkit/io/mesh_reader.h>

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kNames[] = {
      "mesh.dae", "mesh.gltf", "mesh.glb", "mesh.3ds", "mesh.fbx", "mesh.x",   "mesh.3mf", "mesh.ifc",
      "mesh",     "mesh.obj",  "mesh.ply", "mesh.stl", "mesh.off", "mesh.ase", "mesh.lwo", "mesh.ms3d"};
  if (size == 0) return 0;
  const std::string path = graspkit::fuzz::write_input(kNames[data[0] % 16], data + 1, size - 1);
  try {
    graspkit::io::read_mesh(path);
  } catch (const graspkit::Error&) {
  }
  return 0;
}
