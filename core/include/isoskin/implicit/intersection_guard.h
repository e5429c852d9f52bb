#pragma once
// Skin the base skinning keeps apart stays apart (DESIGN.md "Do no harm"). Where two sheets of
// skin lie close at rest (an eyelid on the eyeball, a thumb against the palm, the inner and outer
// lips) and the fields explain them unequally, the correction moves one sheet and not the other,
// and a fraction of a unit makes them cross. The guard finds the triangle pairs that cross after
// the correction but not in the base skinning, and takes back the correction of their vertices
// until none is left.

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/implicit/new_crossings.h"
#include "isoskin/implicit/rest_edges.h"
#include "isoskin/quality/triangle_bvh.h"
#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

class IntersectionGuard {
 public:
  /// Keeps the welded triangles of `mesh` (RestMesh::triangles) and a box tree over them at
  /// rest, refitted to each frame; `crossings` (built for the same mesh) when given, else one of
  /// its own, finds what crosses now and not at rest.
  explicit IntersectionGuard(const RestMesh& mesh);
  IntersectionGuard(const RestMesh& mesh, NewCrossings crossings);

  /// One entry per welded vertex in `base`, `held`, `positions`, `guarded` and `*lastStep`;
  /// posed, model frame. In rounds, while some pair of triangles that share no welded vertex
  /// intersects at `positions` but not at `base` (trianglesIntersect, float positions as the
  /// quality metrics test them), each corrected vertex of the pair is taken back: first to
  /// `*lastStep` when given (the correction without its last stage, the volume guard's bulge),
  /// then its displacement from `base` is halved, `halvings` times, then undone. Contact
  /// vertices (`held`) are taken back only when the pair has no other corrected vertex: what
  /// pressed into a contact moves, not the contact, which would go back into the base
  /// skinning's interpenetration. A crossing that taking skin back makes with skin still
  /// corrected is taken back in the next round, up to `base` itself: nothing is left crossing
  /// that does not cross in `base` (a vertex whose entry in `base` is its position is never
  /// moved). Spikes are taken back the same way,
  /// round by round: of an edge whose distortion |l / l0 - 1| passes `stretchLimit`
  /// (RestEdges), the end corrected further, held or not (a vertex taken back beside one still
  /// corrected is a spike where edges are short). Sets guarded[w] to true for the vertices it
  /// moved; returns the rounds it made (0: nothing crossed or spiked).
  int apply(const std::vector<glm::dvec3>& base, const std::vector<glm::dvec3>* lastStep,
            const std::vector<bool>& held, int halvings, double stretchLimit,
            std::vector<glm::dvec3>& positions, std::vector<bool>& guarded);

  /// The end of a round of a stage that moves single vertices and may add no crossing (the side
  /// repair, the crossing push, the spike smoothing): apply() against `before`, the positions
  /// before the round (no last step), guarded[w] set for the vertices it moved and, with
  /// `moved`, moved[w] for those the round leaves away from `before`. Returns false when it took
  /// the whole round back: another round would do the same.
  bool keepRound(const std::vector<glm::dvec3>& before, const std::vector<bool>& held, int halvings,
                 double stretchLimit, std::vector<glm::dvec3>& positions,
                 std::vector<bool>& guarded, std::vector<bool>* moved = nullptr);

  /// Per welded vertex of `positions` (posed, model frame): whether it is a corner of a pair
  /// of triangles that share no welded vertex and intersect at `positions` but not at rest;
  /// with `of` (one entry per vertex), only the pairs with a triangle of a vertex it marks.
  std::vector<bool> crossingVertices(const std::vector<glm::dvec3>& positions,
                                     const std::vector<bool>* of = nullptr);

  /// The pairs those vertices are corners of (sorted; indices into triangles()).
  std::vector<TrianglePair> crossingPairs(const std::vector<glm::dvec3>& positions,
                                          const std::vector<bool>* of = nullptr);

  const std::vector<glm::uvec3>& triangles() const { return triangles_; }
  const NewCrossings& crossings() const { return crossings_; }

  const RestEdges& edges() const { return edges_; }

 private:
  std::vector<glm::uvec3> triangles_;  // welded ids
  RestEdges edges_;
  TriangleBvh bvh_;  // rest splits; boxes of the frame being guarded
  NewCrossings crossings_;
};

}  // namespace isoskin
