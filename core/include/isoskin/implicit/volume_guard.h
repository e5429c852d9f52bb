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
  /// have no volume and are never changed.
  explicit VolumeGuard(const RestMesh& mesh);

  /// One entry per welded vertex in every array; posed, model frame. For each closed component
  /// whose volume at `positions` is below its rest volume V0: with d = positions - base, n the
  /// unit normal of the base skin and r = max(0, -d.n) n (the inward part of the correction), every
  /// vertex that is not `held` (contact vertices stay on their side of the contact surface)
  /// moves by t r, with the one t in [0, 1] for all of the component that brings its volume back
  /// to V0, or as close as t = 1 (every inward part undone) allows; t by regula falsi on the exact
  /// volume. A component at or above V0 is left as it is, and nothing moves further out than
  /// its base position along the normal: the guard only takes back what the correction did.
  void apply(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
             std::vector<glm::dvec3>& positions) const;

 private:
  std::vector<int> component_;                      // per welded vertex: closed component or -1
  std::vector<std::vector<glm::uvec3>> triangles_;  // per closed component: welded triangles
  std::vector<double> restVolume_;                  // per closed component
};

}  // namespace isoskin
