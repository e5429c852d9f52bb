#pragma once
// The welded rest mesh as an OpenMesh half-edge TriMesh, read off into flat arrays. Private to
// rig/: rest_mesh.cpp builds RestMesh from these; the TriMesh and the OpenMesh headers stay in
// half_edge_mesh.cpp.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {

/// What the TriMesh holds, in welded ids (Rig::welding).
struct HalfEdgeTopology {
  static constexpr uint32_t kNoFace = UINT32_MAX;
  /// Every half-edge (both of each edge): (welded from, welded to, the file triangle of its face
  /// or kNoFace on a boundary).
  std::vector<glm::uvec3> halfEdges;
  std::vector<VertexFan> fan;     // per welded vertex
  VertexRows fans;                // per welded vertex: its ring when its fan is closed (weldedFan)
  size_t collapsedTriangles = 0;  // left out: two or three corners on one welded vertex
  size_t splitTriangles = 0;      // added with split corners
  size_t splitVertices = 0;       // copies made
};

/// Adds `triangles` (welded ids into `positions`, file order) to an OpenMesh TriMesh and reads
/// it off. A collapsed triangle is left out (add_face asserts on it). One that OpenMesh refuses
/// (a complex edge: a third triangle on an edge or a second one wound the same way; a complex
/// vertex, whose fan is closed already; a patch it cannot re-link) waits until all the others
/// are in, then goes in with the fewest new copies of its corners, then the fewest corners
/// replaced, reusing a copy made for an earlier triangle where one fits (so a pinched sheet
/// stays whole on one copy); three new copies always fit, so no triangle is lost. The copies
/// map back to their welded vertex. Deterministic.
///
/// Fans. A welded vertex with split copies is VertexFan::NonManifold. Otherwise its outgoing
/// half-edges, counter-clockwise, give its fan; a gap (a half-edge without a face) between two
/// copies of one welded vertex is no gap in the welded mesh (the split was made for a triangle
/// beside it). No gap: Closed (three or more distinct corners), with the ring starting at the
/// corner after the vertex in its lowest file triangle; one gap: Open; more, or a corner twice:
/// NonManifold.
HalfEdgeTopology readHalfEdgeMesh(const std::vector<glm::vec3>& positions,
                                  const std::vector<glm::uvec3>& triangles);

}  // namespace isoskin
