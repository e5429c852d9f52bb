#pragma once
// Edge distortion against the rest mesh, for the correction's rule against spikes (DESIGN.md
// "Do no harm"): no stage may stretch or squeeze an edge far past the worst edge of the base
// skinning (correction.max_stretch).

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

class RestEdges {
 public:
  /// Keeps the welded one-rings of `mesh` and each one-ring edge's rest length.
  explicit RestEdges(const RestMesh& mesh);

  /// The largest edge distortion |l / l0 - 1| around welded vertex w at `positions` (one entry
  /// per welded vertex, any frame: lengths only); edges of zero rest length count 0.
  double around(size_t w, const std::vector<glm::dvec3>& positions) const;
  /// The mean of the same distortions around w (0 for a vertex without edges).
  double meanAround(size_t w, const std::vector<glm::dvec3>& positions) const;
  /// The distortion of one-ring entry k of w (neighbours().ids[k], k in w's row).
  double at(size_t w, uint32_t k, const std::vector<glm::dvec3>& positions) const;
  /// The rest length of one-ring entry k (neighbours().ids[k]).
  double restLength(uint32_t k) const { return length_[k]; }
  /// The largest over the whole mesh.
  double worst(const std::vector<glm::dvec3>& positions) const;

  const VertexRows& neighbours() const { return neighbours_; }

 private:
  VertexRows neighbours_;
  std::vector<float> length_;  // per one-ring entry
};

}  // namespace isoskin
