#include "isoskin/implicit/crossing_push.h"

#include <stdexcept>

namespace isoskin {
namespace {

glm::dvec3 unitNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double l = glm::length(n);
  return l > 0.0 ? n / l : glm::dvec3(0.0);
}

}  // namespace

int pushCrossingsApart(const std::vector<glm::dvec3>& rest, const SkinBinding& binding,
                       const CorrectionParams& params, const std::vector<glm::dvec3>& base,
                       double stretchLimit, IntersectionGuard& guard, const std::vector<bool>& held,
                       std::vector<glm::dvec3>& positions, std::vector<bool>& guarded,
                       std::vector<bool>& pushed, const std::vector<TrianglePair>* crossing) {
  const size_t n = positions.size();
  if (binding.size() != n || rest.size() != n || base.size() != n || held.size() != n ||
      guarded.size() != n || pushed.size() != n)
    throw std::invalid_argument("pushCrossingsApart: one entry per welded vertex in every array");
  std::vector<bool> movable(n);
  bool any = false;
  for (size_t w = 0; w < n; ++w) {
    movable[w] = !binding.rigid[w];
    any = any || movable[w];
  }
  const std::vector<glm::uvec3>& triangles = guard.triangles();
  std::vector<glm::dvec3> sum(n);
  std::vector<int> count(n);
  int round = 0;
  // One search; after it the crossings can only be those left of the last round's (the guard
  // lets no new one stay).
  std::vector<TrianglePair> pairs;
  if (any && params.crossingPushRounds > 0)
    pairs = crossing ? *crossing : guard.crossingPairs(positions, &movable);
  while (!pairs.empty() && round < params.crossingPushRounds) {
    std::fill(sum.begin(), sum.end(), glm::dvec3(0.0));
    std::fill(count.begin(), count.end(), 0);
    for (const TrianglePair& p : pairs) {
      // Per side: each corner of one triangle through the other's plane, and its way back.
      uint32_t corner[2][3];
      glm::dvec3 way[2][3];
      int through[2] = {0, 0};
      for (int side = 0; side < 2; ++side) {
        const glm::uvec3& a = triangles[side ? p.second : p.first];
        const glm::uvec3& b = triangles[side ? p.first : p.second];
        const glm::dvec3 restNormal = unitNormal(rest[b.x], rest[b.y], rest[b.z]);
        const glm::dvec3 normal = unitNormal(positions[b.x], positions[b.y], positions[b.z]);
        if (restNormal == glm::dvec3(0.0) || normal == glm::dvec3(0.0)) continue;
        for (int k = 0; k < 3; ++k) {
          const uint32_t w = a[k];
          if (!movable[w]) continue;
          const double restSide = glm::dot(rest[w] - rest[b.x], restNormal) >= 0.0 ? 1.0 : -1.0;
          const double offset = glm::dot(positions[w] - positions[b.x], normal);
          if (offset * restSide >= 0.0) continue;
          const double gap = params.contactGap * binding.radius[w];
          corner[side][through[side]] = w;
          way[side][through[side]++] = (restSide * gap - offset) * normal;
        }
      }
      // Both triangles through each other's plane: each goes half the way.
      const double share = through[0] > 0 && through[1] > 0 ? 0.5 : 1.0;
      for (int side = 0; side < 2; ++side)
        for (int k = 0; k < through[side]; ++k) {
          sum[corner[side][k]] += share * way[side][k];
          ++count[corner[side][k]];
        }
    }
    const std::vector<glm::dvec3> before = positions;
    std::vector<glm::dvec3> all = positions;
    for (size_t w = 0; w < n; ++w)
      if (count[w] > 0) all[w] += sum[w] / static_cast<double>(count[w]);
    // A corner pushed out of skin stretches or squeezes its edges, and over a whole clip that
    // adds up (on the quality table's deepest folds, mean edge distortion 0.0916 to 0.0990 with
    // nearly every push kept). So a push may not make a ring worse than it was, unless it stays
    // within crossing_push_stretch of the base skinning's (as the spike limit, the base is the
    // reference: the stages before may have stretched the ring already).
    const RestEdges& edges = guard.edges();
    const bool rings = edges.neighbours().vertexCount() == n;
    bool moved = false;
    for (size_t w = 0; w < n; ++w) {
      if (count[w] == 0) continue;
      const double now = rings ? edges.meanAround(w, all) : 0.0;
      if (!rings || now <= edges.meanAround(w, before) ||
          now <= edges.meanAround(w, base) + params.crossingPushStretch) {
        positions[w] = all[w];
        moved = true;
      }
    }
    if (!moved) break;
    ++round;
    if (!guard.keepRound(before, held, params.intersectionHalvings, stretchLimit, positions,
                         guarded, &pushed))
      break;
    pairs = guard.crossings().stillCrossing(pairs, before, positions);
  }
  return round;
}

}  // namespace isoskin
