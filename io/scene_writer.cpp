#include "scene_writer.h"

#include "../common/error.h"
#include "detail/file_names.h"
#include "mesh_writer.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace graspkit::io {
namespace {

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open for writing");
  file.write(bytes.data(), std::streamsize(bytes.size()));
  if (!file) throw Error(path + ": write failed");
}

// Every group in one mesh, each group's vertices and triangles after the earlier groups'; `ends[g]` is where
// group g's triangles end.
geometry::TriangleMesh merged(const std::vector<SceneGroup>& groups, std::vector<std::size_t>& ends) {
  geometry::TriangleMesh all;
  for (const SceneGroup& g : groups) {
    const auto base = std::int32_t(all.vertices.size());
    all.vertices.insert(all.vertices.end(), g.mesh.vertices.begin(), g.mesh.vertices.end());
    for (geometry::Triangle t : g.mesh.triangles)
      all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    ends.push_back(all.triangles.size());
  }
  return all;
}

// Through the mesh writer: all vertices first, then each group's faces under its `o` line.
std::string obj_scene(const std::vector<SceneGroup>& groups) {
  std::vector<std::size_t> ends;
  const geometry::TriangleMesh all = merged(groups, ends);
  geometry::TriangleMesh part;  // the vertices alone, then each group's faces alone
  part.vertices = all.vertices;
  std::string out = "# graspkit scene\n" + format_mesh(part, "obj");
  part.vertices.clear();
  for (std::size_t g = 0, first = 0; g < groups.size(); first = ends[g++]) {
    part.triangles.assign(all.triangles.begin() + std::ptrdiff_t(first),
                          all.triangles.begin() + std::ptrdiff_t(ends[g]));
    out += "o " + groups[g].name + "\n" + format_mesh(part, "obj");
  }
  return out;
}

std::string glb_scene(const std::vector<SceneGroup>& groups) {
  using nlohmann::json;
  std::string bin;
  json meshes = json::array(), nodes = json::array(), materials = json::array(), accessors = json::array(),
       views = json::array();
  const auto append = [&bin](const void* data, std::size_t bytes) {
    bin.append(static_cast<const char*>(data), bytes);
    while (bin.size() % 4) bin.push_back('\0');
  };
  for (const SceneGroup& g : groups) {
    if (g.mesh.empty()) continue;
    std::vector<float> positions;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (const geometry::Vec3& v : g.mesh.vertices)
      for (int k = 0; k < 3; ++k) {
        positions.push_back(float(v[k]));
        lo[k] = std::min(lo[k], positions.back());
        hi[k] = std::max(hi[k], positions.back());
      }
    std::vector<std::uint32_t> indices;
    for (const geometry::Triangle& t : g.mesh.triangles)
      for (int k = 0; k < 3; ++k) indices.push_back(std::uint32_t(t[k]));
    const std::size_t position_offset = bin.size();
    append(positions.data(), positions.size() * sizeof(float));
    const std::size_t index_offset = bin.size();
    append(indices.data(), indices.size() * sizeof(std::uint32_t));
    const std::size_t view = views.size(), accessor = accessors.size();
    views.push_back({{"buffer", 0},
                     {"byteOffset", position_offset},
                     {"byteLength", positions.size() * 4},
                     {"target", 34962}});
    views.push_back(
        {{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", indices.size() * 4}, {"target", 34963}});
    accessors.push_back({{"bufferView", view},
                         {"componentType", 5126},
                         {"count", g.mesh.vertices.size()},
                         {"type", "VEC3"},
                         {"min", {lo[0], lo[1], lo[2]}},
                         {"max", {hi[0], hi[1], hi[2]}}});
    accessors.push_back(
        {{"bufferView", view + 1}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}});
    materials.push_back(
        {{"name", g.name},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {g.color[0], g.color[1], g.color[2], 1.0}}, {"metallicFactor", 0.0}}},
         {"doubleSided", true}});
    meshes.push_back({{"name", g.name},
                      {"primitives",
                       {{{"attributes", {{"POSITION", accessor}}},
                         {"indices", accessor + 1},
                         {"material", materials.size() - 1}}}}});
    nodes.push_back({{"name", g.name}, {"mesh", meshes.size() - 1}});
  }
  json scene_nodes = json::array();
  for (std::size_t k = 0; k < nodes.size(); ++k) scene_nodes.push_back(k);
  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "graspkit"}}},
               {"scene", 0},
               {"scenes", {{{"nodes", scene_nodes}}}},
               {"nodes", nodes},
               {"meshes", meshes},
               {"materials", materials},
               {"accessors", accessors},
               {"bufferViews", views},
               {"buffers", {{{"byteLength", bin.size()}}}}};
  std::string text = gltf.dump();
  while (text.size() % 4) text.push_back(' ');
  std::string out;
  const auto put32 = [&out](std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); };
  put32(0x46546C67);  // "glTF", little-endian like every field
  put32(2);
  put32(std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
  put32(std::uint32_t(text.size()));
  put32(0x4E4F534A);  // JSON
  out += text;
  put32(std::uint32_t(bin.size()));
  put32(0x004E4942);  // BIN
  out += bin;
  return out;
}

}  // namespace

void write_scene(const std::string& path, const std::vector<SceneGroup>& groups, const SceneNotes& notes) {
  const std::string ext = detail::lower_extension(path);
  if (ext == "html" || ext == "htm") return write_file(path, html_scene(groups, notes));
  if (ext == "obj") return write_file(path, obj_scene(groups));
  if (ext == "glb") return write_file(path, glb_scene(groups));
  if (ext == "ply") {
    std::vector<std::size_t> ends;
    return write_mesh(path, merged(groups, ends));
  }
  throw Error(path + ": cannot write a scene as '" + ext + "' (use .obj, .glb, .ply or .html)");
}

}  // namespace graspkit::io
