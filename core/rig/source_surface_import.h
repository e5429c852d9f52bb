#pragma once
// Fills Rig::surface from the Assimp scene the rig was read from (private to rig_import).

#include <string>
#include <vector>

#include <assimp/scene.h>

#include "isoskin/rig/rig.h"

namespace isoskin {

/// `skinned` are the scene's meshes in the rig (Rig::meshes order), `meshToModel` each scene
/// mesh's transform into the model frame. Appends a warning for a texture it cannot carry
/// (not PNG or JPEG, or missing).
void importSourceSurface(const aiScene& scene, const std::string& path,
                         const std::vector<unsigned>& skinned,
                         const std::vector<glm::mat4>& meshToModel, Rig& rig,
                         std::vector<std::string>& warnings);

}  // namespace isoskin
