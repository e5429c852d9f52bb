// ImplicitDeformer's tangential relaxation between the march's rounds (DESIGN.md "Correction
// (per frame)"; implicit_deformer.h): each vertex off its iso value moves, in the plane normal
// to its field's gradient, toward its one-ring's mean-value centroid or its rest one-ring
// rotated onto the posed one (correction.relaxation_target = arap), by mu = 1 - (|f - iso| -
// 1)^4 of the way. Posed model frame.

#include <algorithm>
#include <cmath>

#include "deformer_state.h"
#include "for_each_welded.h"
#include "isoskin/implicit/arap_target.h"
#include "isoskin/implicit/implicit_deformer.h"

namespace isoskin {

void ImplicitDeformer::relax(std::vector<State>& state) {
  const OneRingWeights& rw = rings_;
  scratch_.resize(positions_.size());
  const double epsilon = params_.correction.epsilon;
  const bool arap = params_.correction.relaxationTarget == RelaxationTarget::Arap;
  forEachWelded(state.size(), [&](size_t w) {
    State& s = state[w];
    const glm::dvec3 p = positions_[w];
    scratch_[w] = p;
    // Vertices on their iso value (mu < 4 epsilon there) stay, and so do the ones whose march
    // has ended for this frame (contact, flat gradient, iteration limit).
    const double iso = binding_.iso[w];
    if ((sticky(s.stop) && !s.active) || !s.cached || std::abs(s.f - iso) < epsilon) return;
    const double e = std::abs(s.f - iso) - 1.0;
    const double mu = std::clamp(1.0 - e * e * e * e, 0.0, 1.0);
    const double g = glm::length(s.grad);
    if (!(mu > 0.0) || !(g > 0.0) || rw.offsets[w] == rw.offsets[w + 1]) return;
    // The target's offset projected on the tangent plane: for the mean-value centroid, the
    // tangential part of sum_j w_j (p_j - p) (the weights sum to 1).
    glm::dvec3 c(0.0);
    if (arap) {
      c = arapOffset(rw, w, rest_, positions_);
    } else {
      for (uint32_t k = rw.offsets[w]; k < rw.offsets[w + 1]; ++k)
        c += rw.weights[k] * (positions_[rw.ids[k]] - p);
    }
    const glm::dvec3 n = s.grad / g;
    c -= glm::dot(c, n) * n;
    scratch_[w] = p + mu * c;
    s.cached = false;
    s.active = true;  // marches again from where the relaxation put it
  });
  positions_.swap(scratch_);
}

}  // namespace isoskin
