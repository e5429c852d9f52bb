#pragma once
// Normals of deformed frames that keep the source's shading: each file vertex's rest normal
// (the file's, with its hard edges, or computed when it has none) turned by the rotation that
// takes its welded vertex's computed rest normal to its computed posed normal. Private to io/.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rig.h"

namespace isoskin {

class FrameNormals {
 public:
  explicit FrameNormals(const Rig& rig);
  /// The rest normals written with the mesh: unit, one per file vertex.
  const std::vector<glm::vec3>& rest() const { return rest_; }
  /// Unit normals of a frame's `positions` (one per file vertex, model frame).
  std::vector<glm::vec3> posed(const std::vector<glm::vec3>& positions) const;

 private:
  const Rig& rig_;
  std::vector<glm::uvec3> welded_;
  std::vector<uint32_t> representative_;
  std::vector<glm::vec3> weldedRest_;  // computed, per welded id
  std::vector<glm::vec3> rest_;        // per file vertex
};

}  // namespace isoskin
