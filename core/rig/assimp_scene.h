#pragma once
// Private to the importer (rig_import.cpp, assimp_clips.cpp): reading a file into an Assimp
// scene, and finding nodes in it. Assimp's headers stay out of the public headers.

#include <string>
#include <vector>

#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <glm/glm.hpp>

namespace isoskin {

/// Reads `path` into `importer` and returns its scene (owned by `importer`). Refuses (InputError
/// naming the file) a missing, non-regular or empty file and one Assimp cannot read; a glTF
/// file goes through preflightGltf first (its warnings appended). Triangulated, points and
/// lines dropped, the file's vertices kept (no joining) and every influence kept.
const aiScene& readScene(Assimp::Importer& importer, const std::string& path,
                         std::vector<std::string>& warnings);

/// True for a .gltf or .glb file name (any case).
bool isGltf(const std::string& path);

/// Assimp's row-major matrix as a glm (column-major) one.
glm::mat4 toGlm(const aiMatrix4x4& m);
/// The node's transform to the scene root (its ancestors' transforms applied).
glm::mat4 nodeGlobal(const aiNode* n);
/// The first node, depth first from `n`, that instances mesh `mesh`, or nullptr.
const aiNode* findMeshNode(const aiNode* n, unsigned mesh);
/// The node a bone names. Files may give a mesh node the name of a bone (the Quaternius robot
/// does), so a node without meshes wins over one with meshes. nullptr when none has the name.
const aiNode* findJointNode(const aiNode* n, const aiString& name);

}  // namespace isoskin
