#pragma once
// Welding of vertices that the file duplicated only for UV or normal seams.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rig.h"  // Welding, SparseWeights

namespace isoskin {

/// Welds positions that coincide within `tolerance` (model units; the rig uses 1e-6 of the
/// bounding diagonal). Positions that are bit-identical always weld. The welded id of a vertex
/// is the order of first appearance, so welding is deterministic.
///
/// Given `weights` (one row per position), two coincident vertices weld only when their skins
/// agree too (no joint's weight differs by more than kSeamWeightTolerance): a seam duplicate is
/// one skin vertex, while two pieces that merely touch at rest (a robot's shin and thigh plates)
/// come apart when posed, and welded they would move as one.
Welding weldByPosition(const std::vector<glm::vec3>& positions, float tolerance,
                       const SparseWeights* weights = nullptr);

/// Largest difference of one joint's weight between two vertices that still weld as a seam.
constexpr float kSeamWeightTolerance = 0.01f;

}  // namespace isoskin
