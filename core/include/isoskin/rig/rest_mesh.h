#pragma once
// The welded rest mesh: the topology every stage shares, built once per rig.
//
// The welded triangles (Rig::welding ids, so seam duplicates are one vertex) go into one
// OpenMesh half-edge TriMesh (rig/half_edge_mesh.h, private to rig/); the one-rings, fans,
// edges, closed components and the topology report below are read off it, and the per-frame
// loops (Delta Mush, the implicit relaxation and smoothing, the quality metrics) use these flat
// arrays, never half-edge walks. OpenMesh stays out of this header.
//
// Non-manifold input. OpenMesh refuses a triangle that would give an edge a third triangle or a
// second one wound the same way, or touch a vertex whose fan is closed already. Such a triangle is
// added after all the others, with as few of its corners as possible replaced by split copies
// of their vertices (readHalfEdgeMesh); the flat arrays map the copies back to the welded vertex,
// so nothing is lost: the one-rings hold every triangle's edges, the normals every triangle's
// area, and the edge counts judge every welded edge by all of its triangles. A triangle whose
// corners weld together (it has no area) stays out of the half-edge mesh (OpenMesh asserts on
// it) but still links its two distinct corners in the one-rings, as the file's triangle does.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/rig.h"

namespace isoskin {

/// Rows of welded vertex ids, compressed: row v is ids[offsets[v] .. offsets[v + 1]).
struct VertexRows {
  std::vector<uint32_t> offsets{0};  // size vertexCount() + 1
  std::vector<uint32_t> ids;

  size_t vertexCount() const { return offsets.size() - 1; }
  uint32_t size(size_t v) const { return offsets[v + 1] - offsets[v]; }
};

/// How the triangles of a welded vertex sit around it.
enum class VertexFan : uint8_t {
  Isolated,     // in no triangle with area
  Closed,       // one closed fan of three or more triangles, consistently wound (interior)
  Open,         // one open fan (a boundary vertex)
  NonManifold,  // anything else: several fans (a bow-tie), a complex edge, a split vertex
};

/// What the topology looks like, for `info` and the importer's warnings.
struct MeshTopology {
  size_t boundaryEdges = 0;        // welded edges with one triangle (open edges)
  size_t nonManifoldEdges = 0;     // welded edges with three or more triangles, or two wound alike
  size_t nonManifoldVertices = 0;  // welded vertices whose fan is VertexFan::NonManifold
  size_t collapsedTriangles = 0;   // triangles with two or three corners on one welded vertex
  size_t splitTriangles = 0;       // refused by OpenMesh as given, added with split corners
  size_t splitVertices = 0;        // the copies made for them
  size_t components = 0;           // pieces: triangles joined through shared welded vertices
  size_t closedComponents = 0;
};

/// One line per problem (non-manifold edges or vertices, collapsed triangles), none when the
/// mesh is a clean (possibly open) manifold. Open edges are not a problem: skins have them.
std::vector<std::string> topologyWarnings(const MeshTopology& topology);

struct RestMesh {
  // Per welded vertex (weldedCount entries).
  std::vector<uint32_t> representative;  // the first file vertex welded to it
  std::vector<glm::vec3> positions;      // its rest position (model frame, the representative's)
  /// Area-weighted unit normals at rest (vertex_normals.h, normalised); (0, 0, 0) where the
  /// triangles cancel or there are none.
  std::vector<glm::vec3> normals;
  /// One-ring: the welded vertices sharing a triangle edge with v, ascending, each once.
  VertexRows neighbours;
  std::vector<VertexFan> fan;
  /// For a VertexFan::Closed vertex, its ring in fan order: counter-clockwise seen from outside,
  /// starting at the corner after v in v's first triangle (file order). Empty rows elsewhere.
  VertexRows fans;

  // Per file triangle (rig.triangles order).
  std::vector<glm::uvec3> triangles;        // welded ids, collapsed triangles included
  std::vector<uint32_t> triangleComponent;  // numbered in the order of their first triangle

  // Per component: closed when every welded edge of it has exactly two triangles of it wound
  // opposite ways and none of its triangles collapsed (a closed, oriented surface).
  std::vector<bool> componentClosed;

  /// The welded edges of the triangles with area (x < y), sorted, each once.
  std::vector<glm::uvec2> edges;

  MeshTopology topology;
};

/// Builds the rest mesh of `rig`: its rest positions, triangles and welding (validateRig's
/// invariants hold). Throws std::invalid_argument when a triangle or the welding indexes a
/// missing vertex.
RestMesh buildRestMesh(const Rig& rig);

/// rig.mesh when it was built from the rig as it is now (same welding, welded triangles and
/// rest positions of the welded vertices), else a rest mesh built now. Consumers keep the
/// pointer for as long as they use the arrays.
std::shared_ptr<const RestMesh> restMeshOf(const Rig& rig);

/// Welds the rig's seam duplicates (coincident within 1e-6 of the bounding diagonal, with the
/// same skin, weld.h) and builds its rest mesh into rig.mesh, appending topologyWarnings to
/// `warnings`. Where a triangle indexes a missing vertex it leaves rig.mesh empty (validateRig
/// reports it).
void weldAndBuildMesh(Rig& rig, std::vector<std::string>& warnings);

}  // namespace isoskin
