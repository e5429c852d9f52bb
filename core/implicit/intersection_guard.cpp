#include "isoskin/implicit/intersection_guard.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "isoskin/quality/triangle_bvh.h"

namespace isoskin {

IntersectionGuard::IntersectionGuard(const RestMesh& mesh)
    : IntersectionGuard(mesh, NewCrossings(mesh)) {}

IntersectionGuard::IntersectionGuard(const RestMesh& mesh, NewCrossings crossings)
    : triangles_(mesh.triangles),
      edges_(mesh),
      bvh_(mesh.positions, mesh.triangles),
      crossings_(std::move(crossings)) {}

bool IntersectionGuard::keepRound(const std::vector<glm::dvec3>& before,
                                  const std::vector<bool>& held, int halvings, double stretchLimit,
                                  std::vector<glm::dvec3>& positions, std::vector<bool>& guarded,
                                  std::vector<bool>* moved) {
  const size_t n = positions.size();
  if (guarded.size() != n || (moved && moved->size() != n))
    throw std::invalid_argument("IntersectionGuard::keepRound: one flag per welded vertex");
  std::vector<bool> taken(n);
  apply(before, nullptr, held, halvings, stretchLimit, positions, taken);
  for (size_t w = 0; w < n; ++w) {
    guarded[w] = guarded[w] || taken[w];
    if (moved) (*moved)[w] = (*moved)[w] || positions[w] != before[w];
  }
  return positions != before;
}

std::vector<TrianglePair> IntersectionGuard::crossingPairs(const std::vector<glm::dvec3>& positions,
                                                           const std::vector<bool>* of) {
  std::vector<glm::vec3> now(positions.size());
  for (size_t w = 0; w < now.size(); ++w)
    now[w] = glm::vec3(positions[w]);
  std::vector<bool> tested;
  if (of) {
    tested.resize(triangles_.size());
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const glm::uvec3& tri = triangles_[t];
      tested[t] = (*of)[tri.x] || (*of)[tri.y] || (*of)[tri.z];
    }
  }
  return crossings_.find(now, tested);
}

std::vector<bool> IntersectionGuard::crossingVertices(const std::vector<glm::dvec3>& positions,
                                                      const std::vector<bool>* of) {
  std::vector<bool> out(positions.size());
  for (const TrianglePair& p : crossingPairs(positions, of))
    for (const uint32_t t : {p.first, p.second})
      for (int k = 0; k < 3; ++k)
        out[triangles_[t][k]] = true;
  return out;
}

int IntersectionGuard::apply(const std::vector<glm::dvec3>& base,
                             const std::vector<glm::dvec3>* lastStep, const std::vector<bool>& held,
                             int halvings, double stretchLimit, std::vector<glm::dvec3>& positions,
                             std::vector<bool>& guarded) {
  const size_t n = positions.size();
  if (base.size() != n || held.size() != n || guarded.size() != n ||
      (lastStep && lastStep->size() != n))
    throw std::invalid_argument("IntersectionGuard::apply: one entry per vertex in every array");
  const std::vector<glm::dvec3> input = positions;
  std::vector<glm::vec3> now(n), was(n);
  std::vector<bool> moved(n);
  for (size_t w = 0; w < n; ++w) {
    now[w] = glm::vec3(positions[w]);
    was[w] = glm::vec3(base[w]);
    moved[w] = now[w] != was[w];
  }
  if (moved == std::vector<bool>(n, false)) return 0;  // (no correction, so no spike either)
  std::vector<uint32_t> corrected;                     // a vertex taken back to `base` stays there
  if (edges_.neighbours().vertexCount() == n)
    for (size_t w = 0; w < n; ++w)
      if (positions[w] != base[w]) corrected.push_back(static_cast<uint32_t>(w));
  // Every state of the guard lies between `base`, `lastStep` and `positions`: one tree for all
  // rounds.
  std::vector<Box3> boxes = triangleBoxes(now, triangles_);
  for (size_t t = 0; t < triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      boxes[t].grow(was[triangles_[t][k]]);
      if (lastStep) boxes[t].grow(glm::vec3((*lastStep)[triangles_[t][k]]));
    }
  bvh_.refit(std::move(boxes));
  const TriangleBvh& bvh = bvh_;
  // The crossing pairs with a triangle of a `moved` vertex, at `now`.
  std::vector<bool> tested(triangles_.size());
  auto pairsOfMoved = [&] {
    for (size_t t = 0; t < triangles_.size(); ++t) {
      const glm::uvec3& tri = triangles_[t];
      tested[t] = moved[tri.x] || moved[tri.y] || moved[tri.z];
    }
    return intersectingTrianglePairs(bvh, now, triangles_, triangles_, tested);
  };

  auto crossesAtBase = [&](const TrianglePair& p) {
    const glm::uvec3& a = triangles_[p.first];
    const glm::uvec3& b = triangles_[p.second];
    return trianglesIntersect(was[a.x], was[a.y], was[a.z], was[b.x], was[b.y], was[b.z]);
  };
  std::vector<TrianglePair> pairs = pairsOfMoved();
  std::vector<uint32_t> marked;
  std::vector<int> halved(n, 0);
  int round = 0;
  for (;; ++round) {
    std::fill(moved.begin(), moved.end(), false);
    for (const TrianglePair& p : pairs) {
      if (crossesAtBase(p)) continue;
      const glm::uvec3& a = triangles_[p.first];
      const glm::uvec3& b = triangles_[p.second];
      const uint32_t corners[6] = {a.x, a.y, a.z, b.x, b.y, b.z};
      auto movable = [&](uint32_t w) { return positions[w] != base[w]; };
      bool free = false;
      for (uint32_t w : corners)
        free = free || (!held[w] && movable(w));
      for (uint32_t w : corners)
        if ((!free || !held[w]) && movable(w)) moved[w] = true;
    }
    // A spike: of an edge past the limit, the end corrected further goes back. Only edges with
    // a corrected end can have one to take back (each seen from both ends when both are).
    const VertexRows& rings = edges_.neighbours();
    for (const uint32_t w : corrected)
      for (uint32_t k = rings.offsets[w]; k < rings.offsets[w + 1]; ++k) {
        const uint32_t u = rings.ids[k];
        if (edges_.at(w, k, positions) <= stretchLimit) continue;
        const uint32_t far =
            glm::distance(positions[w], base[w]) >= glm::distance(positions[u], base[u])
                ? static_cast<uint32_t>(w)
                : u;
        if (positions[far] != base[far]) moved[far] = true;
      }
    marked.clear();
    for (size_t w = 0; w < n; ++w)
      if (moved[w]) marked.push_back(static_cast<uint32_t>(w));
    if (marked.empty()) break;
    // The last step goes whole; then halve, so a crossing by a hair costs a hair of the
    // correction; undo in the end.
    for (uint32_t w : marked) {
      if (lastStep && positions[w] != (*lastStep)[w] && halved[w] == 0) {
        positions[w] = (*lastStep)[w];
      } else {
        const double keep = halved[w]++ < halvings ? 0.5 : 0.0;
        positions[w] = base[w] + keep * (positions[w] - base[w]);
      }
      now[w] = glm::vec3(positions[w]);
    }
    // The next round takes back what crossings the move made (with skin still corrected).
    pairs = pairsOfMoved();
  }
  for (size_t w = 0; w < n; ++w)
    if (positions[w] != input[w]) guarded[w] = true;
  return round;
}

}  // namespace isoskin
