#include "half_edge_mesh.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace isoskin {
namespace {

struct HalfEdgeTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  // prev_halfedge_handle in O(1): the fan walks and add_face's checks use it.
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<HalfEdgeTraits>;

/// The TriMesh of the welded triangles and the maps back to the welded mesh.
struct HalfEdgeMesh {
  TriMesh mesh;  // points: welded rest positions (model frame)
  /// Per half-edge vertex: its welded vertex. The first weldedCount half-edge vertices are the
  /// welded vertices themselves; split copies follow.
  std::vector<uint32_t> welded;
  std::vector<uint32_t> triangle;  // per face: its file triangle
  std::vector<uint8_t> split;      // per welded vertex: 1 when it has split copies
  size_t collapsedTriangles = 0;
  size_t splitTriangles = 0;
  size_t splitVertices = 0;
};

using VertexHandle = TriMesh::VertexHandle;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

/// Split copies of one corner tried before a new one: the latest few (a corner rarely has more).
constexpr size_t kCopiesTried = 4;

bool collapsed(const glm::uvec3& t) {
  return t.x == t.y || t.y == t.z || t.z == t.x;
}

/// Whether OpenMesh's add_face accepts the triangle `v` (corners in `fresh`, a bit per corner,
/// stand for new isolated vertices). The same three tests add_face makes, so that it is never
/// called to fail: it would print to std::cerr each time.
bool fits(const TriMesh& m, const VertexHandle (&v)[3], unsigned fresh) {
  HalfedgeHandle he[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const bool newI = (fresh >> i) & 1u, newJ = (fresh >> j) & 1u;
    if (!newI && !m.is_boundary(v[i])) return false;  // complex vertex: its fan is closed
    if (newI || newJ) continue;
    he[i] = m.find_halfedge(v[i], v[j]);
    if (he[i].is_valid() && !m.is_boundary(he[i])) return false;  // complex edge
  }
  // Two existing half-edges in a row that are not yet consecutive: add_face moves the patch
  // between them into another gap at the shared corner, and fails when there is none.
  for (int i = 0; i < 3; ++i) {
    const HalfedgeHandle in = he[i], out = he[(i + 1) % 3];
    if (!in.is_valid() || !out.is_valid() || m.next_halfedge_handle(in) == out) continue;
    HalfedgeHandle gap = m.opposite_halfedge_handle(out);
    do {
      gap = m.opposite_halfedge_handle(m.next_halfedge_handle(gap));
    } while (!m.is_boundary(gap));
    if (gap == in) return false;
  }
  return true;
}

/// Adds the face `v` of file triangle `triangle` (fits() said it goes in).
void addFace(HalfEdgeMesh& he, const VertexHandle (&v)[3], uint32_t triangle) {
  if (!he.mesh.add_face(v[0], v[1], v[2]).is_valid())
    throw std::logic_error("rest mesh: OpenMesh refused a triangle its own tests accept");
  he.triangle.push_back(triangle);
}

/// Adds a triangle that did not fit as given: per corner the choices are the vertex itself, one
/// of its latest split copies, or a new copy; the choice with the fewest new copies, then the
/// fewest replaced corners, wins (ties: the first in that order).
void addWithSplits(HalfEdgeMesh& he, std::vector<std::vector<uint32_t>>& copies,
                   const glm::uvec3& t, uint32_t triangle) {
  constexpr uint32_t kNew = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> choices[3];
  for (int c = 0; c < 3; ++c) {
    choices[c].push_back(t[c]);
    const std::vector<uint32_t>& own = copies[t[c]];
    for (size_t k = 0; k < own.size() && k < kCopiesTried; ++k)
      choices[c].push_back(own[own.size() - 1 - k]);
    choices[c].push_back(kNew);
  }
  std::pair<int, int> best{4, 4};  // (new copies, replaced corners)
  uint32_t pick[3] = {t.x, t.y, t.z};
  for (uint32_t a : choices[0])
    for (uint32_t b : choices[1])
      for (uint32_t c : choices[2]) {
        const uint32_t id[3] = {a, b, c};
        std::pair<int, int> cost{0, 0};
        unsigned fresh = 0;
        VertexHandle v[3];
        for (int k = 0; k < 3; ++k) {
          cost.first += id[k] == kNew ? 1 : 0;
          cost.second += id[k] != t[k] ? 1 : 0;
          fresh |= id[k] == kNew ? 1u << k : 0u;
          v[k] = VertexHandle(id[k] == kNew ? 0 : static_cast<int>(id[k]));
        }
        if (cost >= best || !fits(he.mesh, v, fresh)) continue;
        best = cost;
        std::copy(id, id + 3, pick);
      }
  VertexHandle v[3];
  for (int k = 0; k < 3; ++k) {
    if (pick[k] == kNew) {
      pick[k] = static_cast<uint32_t>(he.mesh.n_vertices());
      // A copy: add_vertex may grow the point array that point() refers into.
      const TriMesh::Point p = he.mesh.point(VertexHandle(static_cast<int>(t[k])));
      he.mesh.add_vertex(p);
      he.welded.push_back(t[k]);
      copies[t[k]].push_back(pick[k]);
      he.split[t[k]] = 1;
      ++he.splitVertices;
    }
    v[k] = VertexHandle(static_cast<int>(pick[k]));
  }
  addFace(he, v, triangle);
  if (best.second > 0) ++he.splitTriangles;
}

HalfEdgeMesh build(const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles) {
  HalfEdgeMesh he;
  const size_t n = positions.size();
  he.mesh.reserve(n, 3 * triangles.size() / 2, triangles.size());
  for (uint32_t w = 0; w < n; ++w) {
    const glm::vec3& p = positions[w];
    he.mesh.add_vertex(TriMesh::Point(p.x, p.y, p.z));
    he.welded.push_back(w);
  }
  he.split.assign(n, 0);
  std::vector<uint32_t> waiting;
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const glm::uvec3& c = triangles[t];
    if (collapsed(c)) {
      ++he.collapsedTriangles;  // add_face asserts on it
      continue;
    }
    const VertexHandle v[3] = {VertexHandle(static_cast<int>(c.x)),
                               VertexHandle(static_cast<int>(c.y)),
                               VertexHandle(static_cast<int>(c.z))};
    if (!fits(he.mesh, v, 0)) {
      waiting.push_back(t);
      continue;
    }
    addFace(he, v, t);
  }
  std::vector<std::vector<uint32_t>> copies(n);
  for (uint32_t t : waiting)
    addWithSplits(he, copies, triangles[t], t);
  return he;
}

/// The fan of welded vertex `w` and, when Closed, its ring into `ring` (readHalfEdgeMesh).
VertexFan weldedFan(const HalfEdgeMesh& he, uint32_t w, std::vector<uint32_t>& ring) {
  ring.clear();
  const TriMesh& m = he.mesh;
  const VertexHandle v(static_cast<int>(w));
  if (m.is_isolated(v)) return VertexFan::Isolated;
  if (he.split[w]) return VertexFan::NonManifold;
  // The outgoing half-edges counter-clockwise: o_i has the face (w, to(o_i), to(o_i+1)), or
  // none (a gap between those two corners).
  std::vector<HalfedgeHandle> out;
  const HalfedgeHandle first = m.halfedge_handle(v);
  HalfedgeHandle h = first;
  do {
    out.push_back(h);
    h = m.ccw_rotated_halfedge_handle(h);
  } while (h != first);
  const size_t k = out.size();
  auto corner = [&](size_t i) { return he.welded[m.to_vertex_handle(out[i % k]).idx()]; };
  // A gap between two copies of one welded vertex closes in the welded mesh.
  std::vector<bool> healed(k, false);
  size_t gaps = 0, start = 0;
  uint32_t lowest = std::numeric_limits<uint32_t>::max();
  for (size_t i = 0; i < k; ++i) {
    if (m.is_boundary(out[i])) {
      healed[i] = corner(i) == corner(i + 1);
      if (!healed[i]) {
        ++gaps;
        start = i + 1;  // an open fan starts after its gap
      }
      continue;
    }
    const uint32_t t = he.triangle[m.face_handle(out[i]).idx()];
    if (gaps == 0 && t < lowest) {
      lowest = t;
      start = i;
    }
  }
  if (gaps > 1) return VertexFan::NonManifold;
  // The ring from `start`, each healed gap's second corner dropped (it repeats the first).
  for (size_t j = 0; j < k; ++j)
    if (j == 0 || !healed[(start + j - 1) % k]) ring.push_back(corner(start + j));
  if (gaps == 0 && healed[(start + k - 1) % k] && ring.size() > 1 && ring.back() == ring.front())
    ring.pop_back();  // the last gap closes on the first corner
  std::vector<uint32_t> sorted = ring;
  std::sort(sorted.begin(), sorted.end());
  const bool distinct = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
  const VertexFan fan = !distinct          ? VertexFan::NonManifold
                        : gaps == 1        ? VertexFan::Open
                        : ring.size() >= 3 ? VertexFan::Closed
                                           : VertexFan::NonManifold;
  if (fan != VertexFan::Closed) ring.clear();
  return fan;
}

}  // namespace

HalfEdgeTopology readHalfEdgeMesh(const std::vector<glm::vec3>& positions,
                                  const std::vector<glm::uvec3>& triangles) {
  const HalfEdgeMesh he = build(positions, triangles);
  const TriMesh& m = he.mesh;
  HalfEdgeTopology out;
  out.halfEdges.reserve(m.n_halfedges());
  for (const auto& h : m.halfedges())
    out.halfEdges.emplace_back(
        he.welded[m.from_vertex_handle(h).idx()], he.welded[m.to_vertex_handle(h).idx()],
        m.is_boundary(h) ? HalfEdgeTopology::kNoFace : he.triangle[m.face_handle(h).idx()]);
  const size_t n = positions.size();
  out.fan.resize(n);
  std::vector<uint32_t> ring;
  for (uint32_t w = 0; w < n; ++w) {
    out.fan[w] = weldedFan(he, w, ring);
    out.fans.ids.insert(out.fans.ids.end(), ring.begin(), ring.end());
    out.fans.offsets.push_back(static_cast<uint32_t>(out.fans.ids.size()));
  }
  out.collapsedTriangles = he.collapsedTriangles;
  out.splitTriangles = he.splitTriangles;
  out.splitVertices = he.splitVertices;
  return out;
}

}  // namespace isoskin
