#pragma once
// Normals of the welded rest mesh: the HRBF samples' normals (DESIGN.md "Samples"). Files such
// as Fox.glb carry none, and seam duplicates carry split ones, so they are always computed.

#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

/// Area-weighted unit normals, one per position, from counter-clockwise `triangles` (indices
/// into `positions`). A vertex in no triangle, or whose triangles cancel, gets (0, 0, 0).
std::vector<glm::vec3> vertexNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<glm::uvec3>& triangles);

}  // namespace isoskin
