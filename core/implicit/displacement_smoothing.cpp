#include "isoskin/implicit/displacement_smoothing.h"

#include <stdexcept>

namespace isoskin {

void smoothDisplacements(const VertexRows& neighbours, const std::vector<glm::dvec3>& base,
                         const std::vector<float>& confidence, const std::vector<bool>& held,
                         int rounds, std::vector<glm::dvec3>& positions) {
  const size_t n = positions.size();
  if (base.size() != n || confidence.size() != n || held.size() != n ||
      neighbours.vertexCount() != n)
    throw std::invalid_argument("smoothDisplacements: one entry per vertex in every array");
  std::vector<glm::dvec3> d(n), next(n);
  std::vector<bool> fixed(n);
  for (size_t v = 0; v < n; ++v) {
    d[v] = static_cast<double>(confidence[v]) * (positions[v] - base[v]);
    fixed[v] = held[v] || d[v] == glm::dvec3(0.0) || neighbours.size(v) == 0;
  }
  for (int round = 0; round < rounds; ++round) {
    for (size_t v = 0; v < n; ++v) {
      if (fixed[v]) {
        next[v] = d[v];
        continue;
      }
      glm::dvec3 mean(0.0);
      for (uint32_t k = neighbours.offsets[v]; k < neighbours.offsets[v + 1]; ++k)
        mean += d[neighbours.ids[k]];
      next[v] = 0.5 * (d[v] + mean / static_cast<double>(neighbours.size(v)));
    }
    d.swap(next);
  }
  for (size_t v = 0; v < n; ++v)
    positions[v] = base[v] + d[v];
}

}  // namespace isoskin
