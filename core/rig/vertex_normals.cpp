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

std::vector<glm::vec3> unitVertexNormals(const std::vector<glm::vec3>& positions,
                                         const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::dvec3> sums;
  vertexNormalSums(std::vector<glm::dvec3>(positions.begin(), positions.end()), triangles, sums);
  std::vector<glm::vec3> out(sums.size(), glm::vec3(0.0f));
  for (size_t i = 0; i < sums.size(); ++i) {
    const double len = glm::length(sums[i]);
    if (len > 0.0) out[i] = glm::vec3(sums[i] / len);
  }
  return out;
}

}  // namespace isoskin
