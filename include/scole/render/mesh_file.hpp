#pragma once
/// @file mesh_file.hpp
/// Triangle meshes from files (OBJ, STL, glTF 2 and the other formats assimp reads), for
/// pictures: the shuttle plate is data/models/shuttle-plate.obj. No assimp type appears here.
#include <string>

#include "scole/render/scene.hpp"

namespace scole::render {

/// Loads every mesh of the file into one TriangleMesh in the file's own units and frame
/// (node transforms applied): polygons triangulated, identical vertices joined, normals
/// generated where the file has none (flat, per face), points and lines dropped. The colour
/// is TriangleMesh's default. Throws InputError naming the file and assimp's message if the
/// file is missing, unreadable, or has no triangles. Every file is read by scole::ReadInputFile
/// (a regular file of bounded size: a FIFO or a device is refused).
TriangleMesh LoadMesh(const std::string& path);

}  // namespace scole::render
