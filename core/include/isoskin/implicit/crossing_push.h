#pragma once
// Skin crossing skin that nothing before it parted (DESIGN.md "Correction (per frame)"). The
// stages before it part skin by the fields: the march stops at contacts, the side repair puts a
// corner back on its side of an own bone's surface. Where the fields do not explain the skin
// (lips modelled touching, which an animation's jaw closes into each other; a paw folded into
// its wrist), its confidence is 0 and the base skinning's crossings stay
// as they are, and where two bones' fields did not set the sides apart at rest (the home field
// behind the other's) the side repair has no side to put a corner on. The rest mesh has one:
// a corner that has gone through the plane of a triangle it crosses since rest lies on the other
// side of that plane now.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/implicit/intersection_guard.h"
#include "isoskin/implicit/skin_binding.h"

namespace isoskin {

/// In up to params.crossing_push_rounds rounds: of every pair of triangles that crosses at
/// `positions` and not at rest (IntersectionGuard::crossingPairs), each corner of one triangle
/// that is now on the other side of the other triangle's plane than at rest, outside a rigid
/// component (SkinBinding::rigid), goes back along that plane's normal to contact_gap r (its
/// binding radius) on its rest side: half the way when the other triangle has a corner through
/// this one's plane too, all of it when not; a corner pushed by several triangles goes by the
/// mean of their pushes. A push is kept where the mean distortion |l / l0 - 1| of the corner's
/// one-ring edges, with the round's other pushes made, is no more than before the round or at
/// most params.crossing_push_stretch above that of `base` (this pose's base skinning). Then the
/// guard takes back what the round made cross or spike (IntersectionGuard::apply against the
/// positions before the round, `held` and `stretchLimit` as there), so the push never adds a
/// crossing. Stops when nothing crosses, a round keeps no push, or the guard took a round back
/// entirely. One entry per welded vertex in every array; posed, model frame, but `rest`: the
/// rest positions of the mesh the guard was built on. Sets guarded[w] for the vertices the
/// guard moved and pushed[w] for those the push moved; returns the rounds made. `crossing`: the
/// pairs that cross at `positions` and not at rest when they are known (the fold relaxation's,
/// sorted), else the guard finds them. Deterministic (serial, pairs in order).
int pushCrossingsApart(const std::vector<glm::dvec3>& rest, const SkinBinding& binding,
                       const CorrectionParams& params, const std::vector<glm::dvec3>& base,
                       double stretchLimit, IntersectionGuard& guard, const std::vector<bool>& held,
                       std::vector<glm::dvec3>& positions, std::vector<bool>& guarded,
                       std::vector<bool>& pushed,
                       const std::vector<TrianglePair>* crossing = nullptr);

}  // namespace isoskin
