#pragma once
// Spikes the stages made (DESIGN.md "Do no harm"). The stages after the march move single
// vertices: the side repair puts a corner onto its crease surface however partial its
// confidence, the guard takes some vertices back and leaves their neighbours, the contact
// smoothing and the bulges move one side of a crease. A vertex moved so stands out of its
// neighbours' skin: the edges around it stretch or squeeze far more than the base skinning's
// (the horse lying down, Sleep: an edge at 2.46 times its rest length at a crease-held vertex
// of confidence 0.25 that the side repair had put 0.094 from DQS; core/implicit/LIMITS.md).
// Such a vertex takes the mean of its neighbours' corrections instead of its own.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/base/params.h"
#include "isoskin/implicit/intersection_guard.h"
#include "isoskin/implicit/skin_binding.h"

namespace isoskin {

/// In up to params.spike_rounds rounds: every vertex outside a rigid component
/// (SkinBinding::rigid) that the correction moved from `base` (this pose's base skinning), one of
/// whose one-ring edges has a distortion |l / l0 - 1| (RestEdges, the guard's) more than
/// params.spike_excess above the same edge's in `base`, goes to base + the mean of its one-ring
/// neighbours' displacements from `base`, kept where that lowers the mean distortion of its
/// one-ring edges, the others as at the round's start (so the order does not matter). The
/// spike's neighbours, whose edges to it are stretched too, come toward it as it comes down: a
/// round is one step of smoothing of the correction over the distorted skin. (Moving only the
/// tip, the vertex that stands out most among its neighbours, left the horse's Sleep at a mean
/// edge distortion of 0.0923 under tracking, against 0.0900.) Then the guard
/// takes back what the round made cross or spike (IntersectionGuard::apply against the positions
/// before the round, `held` and `stretchLimit` as there), so the smoothing never adds a crossing.
/// Stops after a round that keeps no move or whose moves the guard took back entirely. One entry
/// per welded vertex in every array; posed, model frame. Sets guarded[w] for the vertices the
/// guard moved and smoothed[w] for those the smoothing moved; returns the rounds made.
int smoothSpikes(const SkinBinding& binding, const CorrectionParams& params,
                 const std::vector<glm::dvec3>& base, double stretchLimit, IntersectionGuard& guard,
                 const std::vector<bool>& held, std::vector<glm::dvec3>& positions,
                 std::vector<bool>& guarded, std::vector<bool>& smoothed);

}  // namespace isoskin
