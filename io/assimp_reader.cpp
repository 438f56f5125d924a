#include "detail/native_readers.h"

#include "../common/error.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace graspkit::io::detail {

RawMesh read_with_assimp(const std::string& path) {
  Assimp::Importer importer;
  // Points and lines are not surfaces: let assimp drop them rather than hand back two-index faces.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Node transforms are applied so that multi-part scenes (glTF, DAE) come out assembled; no vertex joining
  // here, graspkit welds by exact position itself.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) throw Error(importer.GetErrorString());
  RawMesh mesh;
  mesh.single_precision = sizeof(ai_real) == sizeof(float);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const long long base = (long long)mesh.vertices.size();
    for (unsigned v = 0; v < part->mNumVertices; ++v)
      mesh.vertices.emplace_back(part->mVertices[v].x, part->mVertices[v].y, part->mVertices[v].z);
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
        mesh.triangles.push_back({base + face.mIndices[0], base + face.mIndices[k], base + face.mIndices[k + 1]});
    }
  }
  return mesh;
}

}  // namespace graspkit::io::detail
