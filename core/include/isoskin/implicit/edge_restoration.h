#pragma once
// The shown skin's edge lengths given back (DESIGN.md "Do no harm"). Every stage of the
// correction moves vertices one at a time, along gradients that differ from vertex to vertex,
// and the skin's edges stretch and squeeze: at the male's Man_Sitting frame 100 the median edge
// distortion |l / l0 - 1| was 0.006 after the correction, DQS's 0.002 (core/implicit/LIMITS.md,
// "What more correction costs: the edges"). This is one global as-rigid-as-possible solve
// (Sorkine and Alexa, "As-Rigid-As-Possible Surface Modeling", SGP 2007, Eq. 3 with the local
// rotations of Eq. 5-6 and the global step of Eq. 9), in which each vertex may slide along the
// skin but keeps its place across it: where the skin is (the iso-surface it reached, a contact)
// stays what the correction made it; how the skin is spread over that surface comes back toward
// the rest shape.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

/// Minimises, over the positions x (one per welded vertex, posed model frame; `positions` p
/// holds the input and receives the result),
///   sum_i sum_{j in N(i)} w_ij |(x_i - x_j) - R_i (r_i - r_j)|^2
///   + sum_i k_i (normalHold (n_i . (x_i - p_i))^2 + 0.01 |x_i - p_i|^2),
/// with `rings` the welded one-rings (RestMesh::neighbours), r = `rest` (rest frame, per welded
/// vertex), w_ij = 1 / |r_i - r_j|^2 (so a term is a relative change of length: a short edge
/// counts as much as a long one, as in the edge distortion), k_i = sum_j w_ij, n_i the
/// area-weighted normal of p at i over `triangles` (welded ids), and R_i the rotation (det +1)
/// best mapping i's rest edges onto its edges in p (from the SVD of their weighted covariance,
/// bestRotation). The last term keeps the solution unique where nothing else holds a piece in
/// place. Vertices with fixed[i] keep p_i. One local step (the rotations from p), then up to
/// `iterations` steps of conjugate gradients (preconditioned by one scalar per vertex, the
/// largest eigenvalue of its 3 x 3 diagonal block) from p on the 3n x 3n system of Eq. 9 with
/// the normal and pull terms added, stopping early once the whole skin solves it to rounding:
/// at rest (p = r), or where the skin only turned as a whole, p stays to the bit.
/// Deterministic (parallel per vertex, reductions in order).
void restoreEdgeLengths(const VertexRows& rings, const std::vector<glm::dvec3>& rest,
                        const std::vector<glm::uvec3>& triangles, const std::vector<bool>& fixed,
                        int iterations, double normalHold, std::vector<glm::dvec3>& positions);

}  // namespace isoskin
