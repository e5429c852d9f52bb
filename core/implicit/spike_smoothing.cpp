#include "isoskin/implicit/spike_smoothing.h"

#include <algorithm>
#include <stdexcept>

namespace isoskin {

int smoothSpikes(const SkinBinding& binding, const CorrectionParams& params,
                 const std::vector<glm::dvec3>& base, double stretchLimit, IntersectionGuard& guard,
                 const std::vector<bool>& held, std::vector<glm::dvec3>& positions,
                 std::vector<bool>& guarded, std::vector<bool>& smoothed) {
  const size_t n = positions.size();
  if (base.size() != n || held.size() != n || guarded.size() != n || smoothed.size() != n ||
      binding.rigid.size() != n)
    throw std::invalid_argument("smoothSpikes: one entry per welded vertex in every array");
  const RestEdges& edges = guard.edges();
  const VertexRows& rows = edges.neighbours();
  if (rows.vertexCount() != n)
    throw std::invalid_argument("smoothSpikes: the guard is of another mesh");
  std::vector<double> baseDistortion(rows.ids.size());  // per one-ring entry, fixed all rounds
  for (size_t w = 0; w < n; ++w)
    for (uint32_t k = rows.offsets[w]; k < rows.offsets[w + 1]; ++k)
      baseDistortion[k] = edges.at(w, k, base);
  int round = 0;
  while (round < params.spikeRounds) {
    const std::vector<glm::dvec3> before = positions;
    std::vector<glm::dvec3> probe = before;  // the round's start with one vertex moved
    bool moved = false;
    for (size_t w = 0; w < n; ++w) {
      const uint32_t count = rows.size(w);
      if (binding.rigid[w] || count == 0 || before[w] == base[w]) continue;
      double excess = 0.0;
      for (uint32_t k = rows.offsets[w]; k < rows.offsets[w + 1]; ++k)
        excess = std::max(excess, edges.at(w, k, before) - baseDistortion[k]);
      if (!(excess > params.spikeExcess)) continue;
      glm::dvec3 mean(0.0);
      for (uint32_t k = rows.offsets[w]; k < rows.offsets[w + 1]; ++k)
        mean += before[rows.ids[k]] - base[rows.ids[k]];
      probe[w] = base[w] + mean / static_cast<double>(count);
      if (edges.meanAround(w, probe) < edges.meanAround(w, before)) {
        positions[w] = probe[w];
        moved = true;
      }
      probe[w] = before[w];
    }
    if (!moved) break;
    ++round;
    if (!guard.keepRound(before, held, params.intersectionHalvings, stretchLimit, positions,
                         guarded, &smoothed))
      break;
  }
  return round;
}

}  // namespace isoskin
