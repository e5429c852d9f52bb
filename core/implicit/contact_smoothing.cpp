// ImplicitDeformer's smoothing of the contact regions (implicit_deformer.h: after the march).

#include <algorithm>

#include "deformer_state.h"
#include "for_each_welded.h"
#include "isoskin/implicit/implicit_deformer.h"

namespace isoskin {

void ImplicitDeformer::smoothContacts(std::vector<State>& state, const TrackingStep* trackingStep) {
  const CorrectionParams& c = params_.correction;
  const OneRingWeights& rw = rings_;
  const size_t n = state.size();
  bool any = false;
  std::vector<float> weight(n), next(n);
  for (size_t w = 0; w < n; ++w) {
    weight[w] = state[w].stop == StopReason::Contact ? 1.0f : 0.0f;
    any = any || weight[w] > 0.0f;
  }
  if (!any || c.smoothingIterations == 0) return;
  // Diffuse the weights: each ring away from the contact gets half its neighbour's weight.
  for (int ring = 0; ring < c.smoothingRings; ++ring) {
    forEachWelded(n, [&](size_t w) {
      float m = weight[w];
      for (uint32_t k = rw.offsets[w]; k < rw.offsets[w + 1]; ++k)
        m = std::max(m, 0.5f * weight[rw.ids[k]]);
      next[w] = m;
    });
    weight.swap(next);
  }
  scratch_.resize(n);
  for (int it = 0; it < c.smoothingIterations; ++it) {
    forEachWelded(n, [&](size_t w) {
      const glm::dvec3 p = positions_[w];
      const uint32_t b = rw.offsets[w], e = rw.offsets[w + 1];
      if (weight[w] == 0.0f || b == e) {
        scratch_[w] = p;
        return;
      }
      glm::dvec3 mean(0.0);
      for (uint32_t k = b; k < e; ++k)
        mean += positions_[rw.ids[k]];
      mean /= static_cast<double>(e - b);
      scratch_[w] = p + 0.5 * static_cast<double>(weight[w]) * (mean - p);
    });
    positions_.swap(scratch_);
  }
  // The smoothing shrinks what it moves; the vertices around the contact that had converged
  // march back to their iso value (a plain Laplacian alone lost 5% of the Fox's volume).
  for (size_t w = 0; w < n; ++w) {
    if (weight[w] == 0.0f) continue;
    State& s = state[w];
    s.cached = false;
    if (s.stop == StopReason::Converged) s.active = true;
  }
  march(state, c.rounds - 1, trackingStep);
}

}  // namespace isoskin
