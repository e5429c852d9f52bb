#pragma once
// Area-weighted vertex normals: the rest mesh's (rest_mesh.h, the HRBF samples' normals,
// DESIGN.md "Samples"; files such as Fox.glb carry none and seams carry split ones, so they are
// always computed) and Delta Mush's on each smoothed frame.

#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

/// Per position, the sum of cross(b - a, c - a) over the counter-clockwise `triangles` (a, b, c)
/// it is a corner of: the area-weighted normal, not normalised (each term's length is twice the
/// triangle's area, so a collapsed triangle adds exactly zero). Fills `sums` with one entry per
/// position; sums in triangle order, so the result is the same bits on every run.
void vertexNormalSums(const std::vector<glm::dvec3>& positions,
                      const std::vector<glm::uvec3>& triangles, std::vector<glm::dvec3>& sums);

/// vertexNormalSums normalised: unit area-weighted normals, (0, 0, 0) where the triangles
/// cancel or there are none.
std::vector<glm::vec3> unitVertexNormals(const std::vector<glm::vec3>& positions,
                                         const std::vector<glm::uvec3>& triangles);

}  // namespace isoskin
