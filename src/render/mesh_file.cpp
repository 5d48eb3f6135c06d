// Mesh files through assimp (libassimp-dev 5.2). assimp keeps its NullLogger: nothing printed.
#include "scole/render/mesh_file.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "scole/core/error.hpp"

namespace scole::render {

TriangleMesh LoadMesh(const std::string& path) {
  Assimp::Importer importer;
  // Points and lines are dropped, so that only triangles are left after triangulation.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError({path}, "", std::string("cannot load the mesh: ") + importer.GetErrorString());

  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !in->HasNormals()) continue;
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      const aiVector3D& n = in->mNormals[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
      mesh.normals.emplace_back(n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + static_cast<int>(face.mIndices[k]));
    }
  }
  if (mesh.indices.empty()) throw InputError({path}, "", "the mesh file has no triangles");
  return mesh;
}

}  // namespace scole::render
