#include "isoskin/implicit/rest_edges.h"

#include <algorithm>
#include <cmath>

namespace isoskin {

RestEdges::RestEdges(const RestMesh& mesh) : neighbours_(mesh.neighbours) {
  length_.resize(neighbours_.ids.size());
  for (size_t w = 0; w < neighbours_.vertexCount(); ++w)
    for (uint32_t k = neighbours_.offsets[w]; k < neighbours_.offsets[w + 1]; ++k)
      length_[k] = glm::distance(mesh.positions[w], mesh.positions[neighbours_.ids[k]]);
}

double RestEdges::at(size_t w, uint32_t k, const std::vector<glm::dvec3>& positions) const {
  if (length_[k] <= 0.0f) return 0.0;
  const double l = glm::distance(positions[w], positions[neighbours_.ids[k]]);
  return std::abs(l / static_cast<double>(length_[k]) - 1.0);
}

double RestEdges::around(size_t w, const std::vector<glm::dvec3>& positions) const {
  double worst = 0.0;
  for (uint32_t k = neighbours_.offsets[w]; k < neighbours_.offsets[w + 1]; ++k)
    worst = std::max(worst, at(w, k, positions));
  return worst;
}

double RestEdges::meanAround(size_t w, const std::vector<glm::dvec3>& positions) const {
  const uint32_t b = neighbours_.offsets[w], e = neighbours_.offsets[w + 1];
  double sum = 0.0;
  for (uint32_t k = b; k < e; ++k)
    sum += at(w, k, positions);
  return e > b ? sum / static_cast<double>(e - b) : 0.0;
}

double RestEdges::worst(const std::vector<glm::dvec3>& positions) const {
  double worst = 0.0;
  for (size_t w = 0; w < neighbours_.vertexCount(); ++w)
    worst = std::max(worst, around(w, positions));
  return worst;
}

}  // namespace isoskin
