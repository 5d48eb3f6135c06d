// Mesh files through assimp (libassimp-dev 5.2). assimp keeps its NullLogger: nothing printed.
#include "scole/render/mesh_file.hpp"

#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "scole/core/error.hpp"
#include "scole/core/input_file.hpp"

namespace scole::render {
namespace {

// assimp's file access through scole::ReadInputFile: every file an importer opens (the mesh
// and what it names, an OBJ's .mtl) is a regular file of bounded size, read once into memory;
// a FIFO or /dev/zero is refused, with the reason kept for the error message.
class InputFiles : public Assimp::IOSystem {
 public:
  bool Exists(const char* file) const override {
    std::error_code ec;
    return std::filesystem::exists(file, ec);  // a stat: opens nothing
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;  // read only
    try {
      const std::string text = ReadInputFile(file);
      auto* bytes = new uint8_t[text.size() + 1];
      std::memcpy(bytes, text.data(), text.size());
      return new Assimp::MemoryIOStream(bytes, text.size(), /*own=*/true);
    } catch (const InputError& e) {
      // A missing file is assimp's to judge (an OBJ's .mtl is optional); a special or huge
      // file is refused even when assimp would go on without it.
      if (error.empty() && e.message() != "cannot open file") error = e.what();
      return nullptr;
    }
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }
  std::string error;  ///< the first file refused for what it is, as ReadInputFile said why
};

}  // namespace

TriangleMesh LoadMesh(const std::string& path) {
  Assimp::Importer importer;
  auto* files = new InputFiles;  // the importer owns it
  importer.SetIOHandler(files);
  // Points and lines are dropped, so that only triangles are left after triangulation.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_JoinIdenticalVertices |
                aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!files->error.empty()) throw InputError({path}, "", "cannot load the mesh: " + files->error);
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
