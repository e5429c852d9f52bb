#pragma once
// The axes in which point caches store positions.

#include <string>

#include <glm/glm.hpp>

namespace isoskin {

enum class CacheAxes {
  /// The model frame (rig.h), as the file has it: glTF's +Y up.
  Model,
  /// Blender's frame after its glTF importer turned +Y up into +Z up: (x, -z, y). With it, the
  /// Mesh Cache modifier's default axes (forward +Y, up +Z) fit a glTF import.
  Blender,
};

/// "model" or "blender"; throws InputError naming `option` otherwise.
CacheAxes parseCacheAxes(const std::string& text, const std::string& option = "--cache-axes");

/// `p` (model frame) in the cache's axes.
glm::vec3 toCacheAxes(CacheAxes axes, const glm::vec3& p);

}  // namespace isoskin
