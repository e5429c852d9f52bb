#pragma once
// The as-rigid-as-possible target of a vertex for the tangential relaxation of tracking
// (Vaillant et al. 2014, Sec. 5: the relaxation derived from the ARAP energy; the local
// rotation of Sorkine and Alexa, "As-Rigid-As-Possible Surface Modeling", SGP 2007, Eq. 5-6).
// The vertex's rest one-ring is rotated by the rotation that best maps its rest edges onto its
// posed ones, and placed on the posed ring: where the ring only turned and slid, the target is
// the vertex's rest place in it, whatever the ring's curvature (the mean-value centroid sits
// off a curved ring's vertex along the normal and so moves it under bending).

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/implicit/mean_value_weights.h"

namespace isoskin {

/// For welded vertex `v` with one-ring weights `rings` (summing to 1): t - p_v, where
/// t = sum_j w_j (p_j + R (r_v - r_j)) and R is the rotation (det +1) maximising
/// sum_j |w_j| (p_j - p_v) . R (r_j - r_v) (the polar part of the ring's covariance). `rest`
/// and `posed` are per welded vertex, the rest frame and the posed model frame. A ring that
/// gives no rotation (degenerate, all its edges parallel) keeps R = identity. Zero for an
/// isolated vertex.
glm::dvec3 arapOffset(const OneRingWeights& rings, size_t v, const std::vector<glm::dvec3>& rest,
                      const std::vector<glm::dvec3>& posed);

/// The rotation R (det +1) maximising trace(R S) for the covariance S = sum_j a_j e_j e'_j^T of
/// rest edges e_j and posed edges e'_j (Sorkine and Alexa 2007, Eq. 6: R = V U^T of the SVD
/// U S V^T, a reflection turned into a rotation by flipping the weakest axis). The identity
/// where S has rank 1 or less (all edges parallel).
glm::dmat3 bestRotation(const glm::dmat3& covariance);

}  // namespace isoskin
