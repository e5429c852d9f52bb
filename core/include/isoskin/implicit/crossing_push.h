#pragma once
// Skin crossing skin that nothing before it parted (DESIGN.md "Correction (per frame)"). The
// stages before it part skin by the fields: the march stops at contacts, the side repair puts a
// corner back on its side of an own bone's surface. Where the fields do not explain the skin
// (a horse's lips, modelled touching, which the jaw of an animation closes into each other; a
// fox's paw, folded into its wrist), its confidence is 0 and the base skinning's crossings stay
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
/// binding radius) on its rest side: half the way when the other triangle has a corner that can
/// move too, all of it when not; a corner pushed by several triangles goes by the mean of their
/// pushes. Then the guard takes back what the round made cross or spike (IntersectionGuard::apply
/// against the positions before the round, `held` and `stretchLimit` as there), so the push never
/// adds a crossing. Stops when nothing crosses, a round pushes nothing, or the guard took a round
/// back entirely. One entry per welded vertex in every array; posed, model frame, but `rest`:
/// the rest positions of the mesh the guard was built on. Sets guarded[w] for the vertices the
/// guard moved and pushed[w] for those the push moved; returns the rounds made. Deterministic
/// (serial, pairs in order).
int pushCrossingsApart(const std::vector<glm::dvec3>& rest, const SkinBinding& binding,
                       const CorrectionParams& params, const std::vector<glm::dvec3>& base,
                       double stretchLimit, IntersectionGuard& guard, const std::vector<bool>& held,
                       std::vector<glm::dvec3>& positions, std::vector<bool>& guarded,
                       std::vector<bool>& pushed);

}  // namespace isoskin
