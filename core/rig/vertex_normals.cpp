#include "isoskin/rig/vertex_normals.h"

namespace isoskin {

void vertexNormalSums(const std::vector<glm::dvec3>& positions,
                      const std::vector<glm::uvec3>& triangles, std::vector<glm::dvec3>& sums) {
  sums.assign(positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 n =
        glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
    sums[t.x] += n;
    sums[t.y] += n;
    sums[t.z] += n;
  }
}

}  // namespace isoskin
