#pragma once
// Mean-value weights of each vertex's one-ring (Floater, "Mean value coordinates", CAGD 2003),
// computed once at rest in the vertex's rest tangent plane, for the tangential relaxation of
// implicit skinning (Vaillant et al. 2013, Sec. 4.4; DESIGN.md "Correction (per frame)").
// Because mean-value coordinates have linear precision, the weighted centroid of the one-ring
// projected on the rest tangent plane is the vertex itself: at rest the relaxation moves nothing.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

/// Mean-value coordinates of `x` with respect to the closed polygon `polygon` (in order, either
/// orientation): w_i = (tan(a_{i-1} / 2) + tan(a_i / 2)) / |p_i - x|, a_i the signed angle at x
/// from p_i to p_{i+1}, normalised to sum 1. For x strictly inside a star-shaped polygon the
/// weights are positive and sum_i w_i p_i = x. Falls back to uniform weights when x coincides
/// with a polygon vertex or the sum vanishes. Empty polygon: empty result.
std::vector<double> meanValueCoordinates(const std::vector<glm::dvec2>& polygon,
                                         const glm::dvec2& x);

/// Per-vertex one-ring weights in compressed rows: the neighbours of vertex v are
/// ids[offsets[v] .. offsets[v + 1]) with weights summing to 1 (none for an isolated vertex).
struct OneRingWeights {
  std::vector<uint32_t> offsets{0};
  std::vector<uint32_t> ids;
  std::vector<double> weights;
  /// Per vertex: true when its triangles close a single fan (an interior, manifold vertex:
  /// VertexFan::Closed).
  std::vector<bool> closedFan;

  size_t vertexCount() const { return offsets.size() - 1; }
};

/// For every welded vertex of `mesh` (seam duplicates are one vertex), at `positions` (one per
/// welded vertex, usually mesh.positions): its ring in fan order (RestMesh::fans) and the
/// mean-value coordinates of the vertex with respect to the ring projected on the plane through
/// it with normal `normals[v]` (unit). Boundary and non-manifold vertices get uniform weights
/// over their one-ring (RestMesh::neighbours), and so do rings that fold over in the plane.
OneRingWeights meanValueWeights(const RestMesh& mesh, const std::vector<glm::dvec3>& positions,
                                const std::vector<glm::dvec3>& normals);

}  // namespace isoskin
