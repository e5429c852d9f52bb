#pragma once
// What each welded vertex of a rig is bound to at rest (DESIGN.md "Correction", "Do no harm"):
// which bones' fields describe its skin, the iso value it keeps, how far other bones' fields
// already reach into it, and how far its fields can be trusted there.
//
// Own bones. A vertex's skin is shaped by the bones that move it: the bones of its influences
// (weight >= correction.influence_weight) and their parent and child bones, since the skin
// between a bone and its neighbour is their composition (a crease or a blend). A welded
// component bound to one bone (every weight >= 0.999 on the same joint: a robot's plate, an
// eye) keeps only that bone, so it moves rigidly unless something presses on it. Every other
// bone is an obstacle for the vertex: it only acts through contact.
//
// Rest iso value: the composition of the own bones at the rest position (global_field.h), so a
// bone that merely overlaps the vertex at rest does not decide where its skin belongs.
//
// Rest excess: how far the obstacles' largest field exceeds that iso value at rest (0 for most
// vertices). Contact is judged against it, so the bind pose is a fixed point even where fields
// overlap at rest. Past a joint an own bone's field often exceeds the home bone's at rest too;
// in tracking the crease between them is judged against that (creaseAllowance).
//
// Confidence in [0, 1]: how well the own fields explain the skin at rest, from the distance of
// the rest iso value to 1/2 (where t_r is steep and the iso-surface follows the skin) and from
// the angle between the field's outward gradient and the mesh normal; then capped at each
// neighbour's plus 1 / (confidence_rings + 1), so corrected and uncorrected neighbours meet
// without a seam, and never raised, so skin the fields do not explain keeps its base position.
// The correction of a vertex is scaled by it.
//
// Frames: rest positions in the model rest frame; all indices are welded vertex ids
// (Rig::welding) and bone indices of BakedFields::bones.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/implicit/global_field.h"
#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

struct SkinBinding {
  std::vector<std::vector<uint16_t>> bones;  ///< per vertex: own bones, sorted; may be empty
  std::vector<double> iso;                   ///< per vertex: rest iso value of the own bones
  std::vector<double> excess;                ///< per vertex: rest excess of the obstacles
  /// Per vertex: the bone of its dominant influence when it has a field, else the own bone
  /// whose field wins at rest, or -1 without own bones.
  std::vector<int> home;
  /// Per vertex, one per own bone (as `bones`): the home bone's rest field minus that bone's.
  std::vector<std::vector<float>> lead;
  std::vector<double> radius;     ///< per vertex: r of its dominant bone's field (model units)
  std::vector<float> confidence;  ///< per vertex, in [0, 1]
  /// Per vertex: in a component carried by one bone (weights >= 0.999), which moves rigidly.
  std::vector<bool> rigid;
  /// Per vertex: the rest tangent plane's unit normal, outward: the own fields' gradient where
  /// it is not flat (correction.flat_gradient; the plane the relaxation uses when posed), the
  /// mesh normal elsewhere.
  std::vector<glm::dvec3> normals;

  size_t size() const { return iso.size(); }
};

/// The binding of every welded vertex of `rig` (its rest mesh `mesh`). `field` is the rig's
/// global field (its pose is ignored: it is evaluated at rest). Uses
/// correction.influence_weight and the confidence parameters. Deterministic.
SkinBinding bindSkin(const Rig& rig, const RestMesh& mesh, const GlobalField& field,
                     const CorrectionParams& params);

/// The index of bone `bone` in `binding.bones[vertex]`, or -1.
inline int ownBoneIndex(const SkinBinding& binding, size_t vertex, uint16_t bone) {
  const std::vector<uint16_t>& b = binding.bones[vertex];
  for (size_t i = 0; i < b.size(); ++i)
    if (b[i] == bone) return static_cast<int>(i);
  return -1;
}

/// Whether bone `bone` is one of `binding.bones[vertex]`.
inline bool ownsBone(const SkinBinding& binding, size_t vertex, uint16_t bone) {
  return ownBoneIndex(binding, vertex, bone) >= 0;
}

/// How far the field of own bone `binding.bones[vertex][i]` may exceed the home bone's before
/// the vertex is in contact at their crease (field units). Tracking (`share` given: per welded
/// vertex, the share of the tracked start, 0 at the bind pose; iso_tracker.h) allows what it
/// exceeded it by at rest plus `tolerance` (the lead is a float, and the bind pose skins to the
/// rest shape only to rounding), times 1 - share, so the bind pose is a fixed point and a
/// turned joint's two sides meet on the one surface where the fields are equal. Without
/// `share`, 0: stateless, a vertex on its rest iso value has converged before contact is tested.
inline double creaseAllowance(const SkinBinding& binding, size_t vertex, int i, double tolerance,
                              const std::vector<float>* share) {
  if (share == nullptr) return 0.0;
  const double lead = binding.lead[vertex][static_cast<size_t>(i)];
  return (1.0 - (*share)[vertex]) * std::max(0.0, tolerance - lead);
}

}  // namespace isoskin
