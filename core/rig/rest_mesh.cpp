#include "isoskin/rig/rest_mesh.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "half_edge_mesh.h"
#include "isoskin/rig/vertex_normals.h"
#include "isoskin/rig/weld.h"

namespace isoskin {
namespace {

bool collapsed(const glm::uvec3& t) {
  return t.x == t.y || t.y == t.z || t.z == t.x;
}

VertexRows toRows(std::vector<std::vector<uint32_t>>& rows) {
  VertexRows out;
  out.offsets.reserve(rows.size() + 1);
  for (std::vector<uint32_t>& r : rows) {
    out.ids.insert(out.ids.end(), r.begin(), r.end());
    out.offsets.push_back(static_cast<uint32_t>(out.ids.size()));
  }
  return out;
}

/// Every half-edge's two ends, plus the one edge of a triangle collapsed to an edge; sorted,
/// each once.
VertexRows oneRings(const HalfEdgeTopology& he, const std::vector<glm::uvec3>& triangles,
                    size_t n) {
  std::vector<std::vector<uint32_t>> rows(n);
  for (const glm::uvec3& h : he.halfEdges)
    rows[h.x].push_back(h.y);
  for (const glm::uvec3& t : triangles)
    for (int k = 0; collapsed(t) && k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a == b) continue;
      rows[a].push_back(b);
      rows[b].push_back(a);
    }
  for (std::vector<uint32_t>& r : rows) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  return toRows(rows);
}

/// Components through shared welded vertices (a walk over the one-rings), numbered in the
/// order of their first triangle.
void components(RestMesh& mesh) {
  const size_t n = mesh.neighbours.vertexCount();
  constexpr uint32_t kNone = UINT32_MAX;
  std::vector<uint32_t> ofVertex(n, kNone), stack;
  uint32_t count = 0;
  for (size_t s = 0; s < n; ++s) {
    if (ofVertex[s] != kNone) continue;
    ofVertex[s] = count;
    stack.assign(1, static_cast<uint32_t>(s));
    while (!stack.empty()) {
      const uint32_t v = stack.back();
      stack.pop_back();
      for (uint32_t k = mesh.neighbours.offsets[v]; k < mesh.neighbours.offsets[v + 1]; ++k) {
        const uint32_t u = mesh.neighbours.ids[k];
        if (ofVertex[u] == kNone) {
          ofVertex[u] = count;
          stack.push_back(u);
        }
      }
    }
    ++count;
  }
  std::vector<uint32_t> number(count, kNone);
  mesh.triangleComponent.resize(mesh.triangles.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    uint32_t& c = number[ofVertex[mesh.triangles[t].x]];
    if (c == kNone) {
      c = static_cast<uint32_t>(mesh.componentClosed.size());
      mesh.componentClosed.push_back(true);
    }
    mesh.triangleComponent[t] = c;
  }
}

/// The welded edges from the half-edges that have a face, with how often and which way each
/// is used: an edge of a closed, oriented surface is used twice, once each way. Marks the
/// components that are not closed and counts open and non-manifold edges.
void edgesAndClosure(const HalfEdgeTopology& he, RestMesh& mesh) {
  struct Use {
    uint32_t u, v;
    int direction;  // +1 when used u -> v, -1 when v -> u
    uint32_t component;
  };
  std::vector<Use> uses;
  uses.reserve(he.halfEdges.size());
  for (const glm::uvec3& h : he.halfEdges) {
    if (h.z == HalfEdgeTopology::kNoFace) continue;
    uses.push_back(
        {std::min(h.x, h.y), std::max(h.x, h.y), h.x < h.y ? 1 : -1, mesh.triangleComponent[h.z]});
  }
  std::sort(uses.begin(), uses.end(),
            [](const Use& l, const Use& r) { return l.u != r.u ? l.u < r.u : l.v < r.v; });
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    int direction = 0;
    while (j < uses.size() && uses[j].u == uses[i].u && uses[j].v == uses[i].v)
      direction += uses[j++].direction;
    if (j - i == 1) ++mesh.topology.boundaryEdges;
    if (j - i > 2 || (j - i == 2 && direction != 0)) ++mesh.topology.nonManifoldEdges;
    // The uses of one welded edge share a component: it joins their vertices.
    if (j - i != 2 || direction != 0) mesh.componentClosed[uses[i].component] = false;
    mesh.edges.emplace_back(uses[i].u, uses[i].v);
    i = j;
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (collapsed(mesh.triangles[t])) mesh.componentClosed[mesh.triangleComponent[t]] = false;
}

bool builtFrom(const RestMesh& mesh, const Rig& rig) {
  const Welding& w = rig.welding;
  const size_t n = mesh.representative.size();
  if (n != w.weldedCount || w.toWelded.size() != rig.vertexCount() ||
      mesh.triangles.size() != rig.triangles.size())
    return false;
  for (size_t v = 0; v < w.toWelded.size(); ++v)
    if (w.toWelded[v] >= n || mesh.representative[w.toWelded[v]] > v) return false;
  for (size_t id = 0; id < n; ++id)
    if (w.toWelded[mesh.representative[id]] != id ||
        !(rig.restPositions[mesh.representative[id]] == mesh.positions[id]))
      return false;
  for (size_t t = 0; t < rig.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      if (rig.triangles[t][c] >= w.toWelded.size() ||
          w.toWelded[rig.triangles[t][c]] != mesh.triangles[t][c])
        return false;
  return true;
}

}  // namespace

std::vector<std::string> topologyWarnings(const MeshTopology& t) {
  std::vector<std::string> out;
  if (t.nonManifoldEdges > 0 || t.nonManifoldVertices > 0) {
    std::string s = "the welded mesh is not manifold: " + std::to_string(t.nonManifoldEdges) +
                    " edge(s) have three or more triangles or two wound the same way, " +
                    std::to_string(t.nonManifoldVertices) + " vertex(es) are not one fan";
    if (t.splitTriangles > 0)
      s += " (" + std::to_string(t.splitTriangles) +
           " triangle(s) went into the half-edge mesh on " + std::to_string(t.splitVertices) +
           " split vertex copies)";
    out.push_back(s +
                  "; those vertices relax with uniform weights, and pieces with such edges "
                  "count no volume");
  }
  if (t.collapsedTriangles > 0)
    out.push_back(
        std::to_string(t.collapsedTriangles) +
        " triangle(s) collapse when seams are welded (corners at one position): they have "
        "no area and stay out of the half-edge mesh");
  return out;
}

RestMesh buildRestMesh(const Rig& rig) {
  const Welding& w = rig.welding;
  const size_t n = w.weldedCount;
  if (w.toWelded.size() != rig.vertexCount())
    throw std::invalid_argument("rest mesh: the welding does not match the vertices");
  RestMesh mesh;
  mesh.representative.assign(n, 0);
  for (size_t v = w.toWelded.size(); v-- > 0;) {  // backwards, so the first duplicate wins
    if (w.toWelded[v] >= n) throw std::invalid_argument("rest mesh: the welding is out of range");
    mesh.representative[w.toWelded[v]] = static_cast<uint32_t>(v);
  }
  for (uint32_t v : mesh.representative)
    mesh.positions.push_back(rig.restPositions[v]);
  mesh.triangles.reserve(rig.triangles.size());
  for (const glm::uvec3& t : rig.triangles) {
    if (t.x >= w.toWelded.size() || t.y >= w.toWelded.size() || t.z >= w.toWelded.size())
      throw std::invalid_argument("rest mesh: a triangle indexes a missing vertex");
    mesh.triangles.emplace_back(w.toWelded[t.x], w.toWelded[t.y], w.toWelded[t.z]);
  }

  HalfEdgeTopology he = readHalfEdgeMesh(mesh.positions, mesh.triangles);

  mesh.normals = unitVertexNormals(mesh.positions, mesh.triangles);

  mesh.neighbours = oneRings(he, mesh.triangles, n);
  mesh.fan = std::move(he.fan);
  mesh.fans = std::move(he.fans);

  components(mesh);
  edgesAndClosure(he, mesh);
  MeshTopology& t = mesh.topology;
  t.collapsedTriangles = he.collapsedTriangles;
  t.splitTriangles = he.splitTriangles;
  t.splitVertices = he.splitVertices;
  t.nonManifoldVertices =
      static_cast<size_t>(std::count(mesh.fan.begin(), mesh.fan.end(), VertexFan::NonManifold));
  t.components = mesh.componentClosed.size();
  t.closedComponents = static_cast<size_t>(
      std::count(mesh.componentClosed.begin(), mesh.componentClosed.end(), true));
  return mesh;
}

std::shared_ptr<const RestMesh> restMeshOf(const Rig& rig) {
  if (rig.mesh && builtFrom(*rig.mesh, rig)) return rig.mesh;
  return std::make_shared<const RestMesh>(buildRestMesh(rig));
}

void weldAndBuildMesh(Rig& rig, std::vector<std::string>& warnings) {
  // Only seam duplicates weld: coincident vertices with the same skin.
  const bool weighted = rig.weights.vertexCount() == rig.vertexCount();
  rig.welding = weldByPosition(rig.restPositions, 1e-6f * rig.boundingDiagonal(),
                               weighted ? &rig.weights : nullptr);
  rig.mesh.reset();
  for (const glm::uvec3& t : rig.triangles)
    if (t.x >= rig.vertexCount() || t.y >= rig.vertexCount() || t.z >= rig.vertexCount()) return;
  auto mesh = std::make_shared<const RestMesh>(buildRestMesh(rig));
  for (std::string& s : topologyWarnings(mesh->topology))
    warnings.push_back(std::move(s));
  rig.mesh = std::move(mesh);
}

}  // namespace isoskin
