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

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

class IntersectionGuard {
 public:
  /// Keeps the welded triangles of `mesh` (RestMesh::triangles).
  explicit IntersectionGuard(const RestMesh& mesh);

  /// One entry per welded vertex in `base`, `held`, `positions` and `guarded`; posed, model
  /// frame. In rounds, while some pair of triangles that share no welded vertex intersects at
  /// `positions` but not at `base` (trianglesIntersect, float positions as the quality metrics
  /// test them), the displacement positions - base of the pair's corrected vertices is halved,
  /// `halvings` times, then undone. Contact vertices (`held`) are taken back only when the pair
  /// has no other corrected vertex: what pressed into a contact moves, not the contact, which
  /// would go back into the base skinning's interpenetration. A vertex that a round takes into
  /// a crossing that neither that round found nor the base has goes back to where it was and
  /// moves no more: taking skin back does not cross it with skin still corrected, and the
  /// guard adds no crossing but the base's own. With `spread`, such a crossing is taken back
  /// in the next round instead, up to `base` itself: for a `base` that is the correction minus
  /// a last step (the volume guard's bulge), all of which may go. Sets guarded[w] for the
  /// vertices it moved; returns the rounds it made (0: nothing crossed).
  int apply(const std::vector<glm::dvec3>& base, const std::vector<bool>& held, int halvings,
            bool spread, std::vector<glm::dvec3>& positions, std::vector<bool>& guarded) const;

 private:
  std::vector<glm::uvec3> triangles_;  // welded ids
};

}  // namespace isoskin
