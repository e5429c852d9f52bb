#pragma once
// The triangle pairs of a posed skin that cross now and did not at rest (pairs that cross at
// rest are the model's: a garment over a body, a mouth modelled shut). The intersection guard's
// side repair and the fold relaxation look for the same pairs.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/quality/triangle_bvh.h"
#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

class NewCrossings {
 public:
  /// Keeps the welded triangles of `mesh`, a box tree with their rest splits and the pairs that
  /// cross at rest. Copies share nothing, so one can be built and handed to several users.
  explicit NewCrossings(const RestMesh& mesh);

  /// The pairs (sorted) of welded triangles that share no welded vertex and intersect at `now`
  /// (one position per welded vertex, posed, model frame; trianglesIntersect on float
  /// positions, as the quality metrics test) but not at rest; with `tested` (one entry per
  /// triangle, or empty for all), only pairs with a triangle it marks. Refits the tree.
  std::vector<TrianglePair> find(const std::vector<glm::vec3>& now,
                                 const std::vector<bool>& tested);

  /// The same pairs with both triangles in `among` (triangle indices, ascending), from a tree
  /// built over those alone: cheaper than find when they are few.
  std::vector<TrianglePair> findAmong(const std::vector<glm::vec3>& now,
                                      const std::vector<uint32_t>& among) const;

  /// Of `pairs` (of these triangles, crossing at `before`), those that still cross at `now`
  /// (both one position per welded vertex): a pair none of whose corners moved does, the others
  /// are tested again (trianglesIntersect on float positions). Their order is kept.
  std::vector<TrianglePair> stillCrossing(const std::vector<TrianglePair>& pairs,
                                          const std::vector<glm::dvec3>& before,
                                          const std::vector<glm::dvec3>& now) const;

 private:
  bool crossesAtRest(const TrianglePair& p) const {
    return std::binary_search(restPairs_.begin(), restPairs_.end(), p);
  }

  std::vector<glm::uvec3> triangles_;    // welded ids
  std::vector<TrianglePair> restPairs_;  // sorted
  TriangleBvh bvh_;
};

}  // namespace isoskin
