// ImplicitDeformer's smoothings of the skin shown (implicit_deformer.h: the last stages; in
// tracking mode the next step carries the skin before them).

#include "isoskin/implicit/edge_restoration.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/implicit/spike_smoothing.h"
#include "isoskin/implicit/volume_guard.h"

namespace isoskin {

void ImplicitDeformer::smoothShown(const std::vector<glm::dvec3>& base,
                                   const std::vector<bool>& held, double stretchLimit, bool tracked,
                                   std::vector<glm::dvec3>& positions, std::vector<bool>& guarded,
                                   std::vector<bool>& despiked) {
  const CorrectionParams& c = params_.correction;
  if (c.intersectionGuard && c.spikeRounds > 0) {
    // What the smoothing took of the volume goes back, spread smoothly over and around the
    // smoothed skin (the fold at 165 degrees under tracking: 0.949 without it, 0.986 with it,
    // against 0.991 unsmoothed; not spread and along the smoothed skin's normals, it rippled).
    const std::vector<glm::dvec3> spiked = positions;
    if (smoothSpikes(binding_, c, base, stretchLimit, *intersectionGuard_, held, positions, guarded,
                     despiked) > 0 &&
        c.volumeGuard) {
      const std::vector<glm::dvec3> smoothed = positions;
      volumeGuard_->keep(spiked, base, held, c.volumeBulgeRings, positions);
      intersectionGuard_->keepRound(smoothed, held, c.intersectionHalvings, stretchLimit, positions,
                                    guarded);
    }
  }
  if (tracked && c.edgeRestorationIterations > 0) {
    // The same volume step; the guard against the skin before the solve. Not carried: run
    // before the guards and carried, its slides made the fold cross from 137.5 degrees.
    // Tracking only: in stateless mode it lowered the edges and the pairs as much, but left
    // stateless below tracking on robot_Punch (317.27 pairs a frame against 317.35: a crossing
    // of DQS's at one frame that the stateless correction happens to part), and the issue has
    // tracking cross no more than stateless on every clip (core/implicit/LIMITS.md).
    const std::vector<glm::dvec3> unrestored = positions;
    restoreEdgeLengths(neighbours_, rest_, intersectionGuard_->triangles(), held,
                       c.edgeRestorationIterations, c.edgeRestorationNormalHold, positions);
    if (c.volumeGuard) volumeGuard_->keep(unrestored, base, held, c.volumeBulgeRings, positions);
    if (c.intersectionGuard)
      intersectionGuard_->keepRound(unrestored, held, c.intersectionHalvings, stretchLimit,
                                    positions, guarded);
  }
}

}  // namespace isoskin
