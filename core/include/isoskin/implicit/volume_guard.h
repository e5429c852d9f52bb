#pragma once
// Tissue keeps its volume (DESIGN.md "Do no harm"). Where two bones' fields blend at rest
// (a buttock between pelvis and thigh), bending one bone away takes its share of the blend
// with it, so on the stretched side of the joint the posed iso-surface lies inside the skin
// and the march pulls the skin in: a flat buttock when sitting, a thinner hip. The guard
// gives a closed piece of skin back the volume the correction took below its rest volume, by
// undoing just enough of the inward part of each free vertex's correction.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

class VolumeGuard {
 public:
  /// Rest volumes of the closed components of `mesh` (RestMesh::componentClosed); open ones
  /// have no volume and are never changed. Keeps the welded one-rings.
  explicit VolumeGuard(const RestMesh& mesh);

  /// One entry per welded vertex in every array; posed, model frame. For each closed component
  /// whose volume at `positions` is below its rest volume V0: with d = positions - base, n the
  /// unit normal of the base skin and r = max(0, -d.n) n (the inward part of the correction),
  /// every vertex that is not `held` (contact vertices stay on their side of the contact
  /// surface) moves by t r, with the one t in [0, 1] for all of the component that brings its
  /// volume back to V0, or as close as t = 1 (every inward part undone) allows; t by regula
  /// falsi on the exact volume. A component at or above V0 is left as it is, and nothing moves
  /// further out than its base position along the normal: the guard only takes back what the
  /// correction did.
  void apply(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
             std::vector<glm::dvec3>& positions) const;

  /// Skin pressed flat at a contact comes out around it, as tissue does: for
  /// each closed component below the lesser of V0 and the base skin's volume (the correction
  /// takes no volume the base skinning keeps) whose contact vertices (`held`) went inward
  /// (the first order sum of d.N / 6 over them, N twice the area-weighted normal), the free
  /// skin around the contacts moves out along n by s g b: g is 1 on the contact vertices
  /// spread by `rings` Jacobi rounds of one-ring means over the free skin (so it falls smoothly
  /// to 0 `rings` rings out), b is sized so that s = 1 gives back twice the
  /// contacts' first order loss, and s in [0, 1] meets the target (or is 1). Same arrays as
  /// apply(); rings <= 0: nothing.
  void bulge(const std::vector<glm::dvec3>& base, const std::vector<bool>& held, int rings,
             std::vector<glm::dvec3>& positions) const;
  /// What a smoothing took of a closed component's volume goes back: for each closed component
  /// below its volume at `before`, the skin moves out along the unit normals of `base` (the base
  /// skinning, smooth where the correction may have creased the skin) by t g m, m the mean
  /// distance the smoothing moved its vertices (positions != before), g 1 on those and spread
  /// `rings` Jacobi rounds of one-ring means over the skin around them, `held` vertices
  /// excepted, with the one t in [0, 1] that brings the volume back (or t = 1). So what was
  /// smoothed stays smooth. Same arrays as apply().
  void keep(const std::vector<glm::dvec3>& before, const std::vector<glm::dvec3>& base,
            const std::vector<bool>& held, int rings, std::vector<glm::dvec3>& positions) const;

 private:
  std::vector<int> component_;                      // per welded vertex: closed component or -1
  std::vector<std::vector<glm::uvec3>> triangles_;  // per closed component: welded triangles
  std::vector<double> restVolume_;                  // per closed component
  // Throws std::invalid_argument unless every array has one entry per welded vertex.
  void checkSizes(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
                  const std::vector<glm::dvec3>& positions) const;
  // Per closed component: targets[k] minus its volume at `positions`.
  std::vector<double> deficits(const std::vector<double>& targets,
                               const std::vector<glm::dvec3>& positions) const;
  // Per welded vertex, twice the area-weighted normal of the base skin, over the components
  // with a positive deficit (smooth where the correction may have creased the skin).
  std::vector<glm::dvec3> areaNormals(const std::vector<glm::dvec3>& base,
                                      const std::vector<double>& deficit) const;
  // `rings` Jacobi rounds of one-ring means of g (one entry per welded vertex) over the vertices
  // not `fixed`, so g falls smoothly away from where it was set.
  void spread(const std::vector<bool>& fixed, int rings, std::vector<double>& g) const;
  // Moves component k's vertices by t move, t in [0, 1] where its volume meets `target`
  // (t = 1 when it cannot; unchanged when already there).
  void moveTowards(size_t k, double target, const std::vector<glm::dvec3>& move,
                   std::vector<glm::dvec3>& positions) const;
  VertexRows neighbours_;  // welded one-rings
};

}  // namespace isoskin
