#pragma once
// The last step of the correction (DESIGN.md "Do no harm"): what the fields did to each vertex
// becomes a displacement from the base skinning, scaled by the vertex's confidence
// (skin_binding.h) and smoothed over the mesh, so that a vertex the fields explain poorly keeps
// its base position and no single vertex spikes or folds away from its neighbours.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

/// positions = base + confidence (positions - base), then `rounds` rounds in which every vertex
/// that is not held moves its displacement halfway to the mean displacement of its one-ring
/// (`neighbours`). A vertex is held when `held[v]` is true (contact: it must stay on its side of
/// the contact surface) or when its displacement is exactly zero (skin the correction did not
/// touch stays where the base skinning put it, so nothing spreads into it). One entry per welded
/// vertex in every array; positions are posed, model frame. Deterministic (Jacobi rounds).
void smoothDisplacements(const VertexRows& neighbours, const std::vector<glm::dvec3>& base,
                         const std::vector<float>& confidence, const std::vector<bool>& held,
                         int rounds, std::vector<glm::dvec3>& positions);

}  // namespace isoskin
