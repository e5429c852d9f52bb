#pragma once
// Welding of vertices that the file duplicated only for UV or normal seams.

#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rig.h"  // Welding

namespace isoskin {

/// Welds positions that coincide within `tolerance` (model units; the rig uses 1e-6 of the
/// bounding diagonal). Positions that are bit-identical always weld. The welded id of a vertex
/// is the order of first appearance, so welding is deterministic.
Welding weldByPosition(const std::vector<glm::vec3>& positions, float tolerance);

}  // namespace isoskin
