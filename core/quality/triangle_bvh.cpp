#include "isoskin/quality/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace isoskin {
namespace {

constexpr uint32_t kLeafSize = 4;

using D3 = glm::dvec3;
using D2 = glm::dvec2;

int sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

/// Side of `p` with respect to the plane through `origin` with normal `n`: +1, 0 or -1. A point
/// closer to the plane than `tolerance` (model units) is on it: the inputs are floats, so a
/// point that lies in the plane exactly (the flat side strips of a prism) lands within their
/// rounding of it once the mesh is rotated, and an exact sign there would be noise.
int side(const D3& n, const D3& origin, const D3& p, double tolerance) {
  const double d = glm::dot(n, p - origin);
  return std::abs(d) <= tolerance * glm::length(n) ? 0 : sign(d);
}

/// Sign of the triple product (b - a, c - a, d - a): on which side of the line (c, d) the
/// directed line (a, b) passes.
int orient3(const D3& a, const D3& b, const D3& c, const D3& d) {
  return sign(glm::dot(b - a, glm::cross(c - a, d - a)));
}

int orient2(const D2& a, const D2& b, const D2& c) {
  return sign((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

/// `p`, known to be collinear with (a, b), lies between them.
bool withinBox2(const D2& a, const D2& b, const D2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Closed 2D segment-segment intersection, collinear overlaps included.
bool segmentsIntersect2(const D2& p0, const D2& p1, const D2& q0, const D2& q1) {
  const int d0 = orient2(q0, q1, p0), d1 = orient2(q0, q1, p1);
  const int d2 = orient2(p0, p1, q0), d3 = orient2(p0, p1, q1);
  if (d0 * d1 < 0 && d2 * d3 < 0) return true;
  return (d0 == 0 && withinBox2(q0, q1, p0)) || (d1 == 0 && withinBox2(q0, q1, p1)) ||
         (d2 == 0 && withinBox2(p0, p1, q0)) || (d3 == 0 && withinBox2(p0, p1, q1));
}

/// Closed point-in-triangle in 2D; a triangle of zero area contains nothing (its edges are
/// tested separately by the callers).
bool pointInTriangle2(const D2& p, const D2 t[3]) {
  const int s0 = orient2(t[0], t[1], p), s1 = orient2(t[1], t[2], p), s2 = orient2(t[2], t[0], p);
  if (orient2(t[0], t[1], t[2]) == 0) return false;
  const bool hasPos = s0 > 0 || s1 > 0 || s2 > 0, hasNeg = s0 < 0 || s1 < 0 || s2 < 0;
  return !(hasPos && hasNeg);
}

/// The two coordinates kept when projecting along the dominant axis of `n`.
std::pair<int, int> projectionAxes(const D3& n) {
  const D3 a = glm::abs(n);
  if (a.x >= a.y && a.x >= a.z) return {1, 2};
  if (a.y >= a.z) return {2, 0};
  return {0, 1};
}

D2 project(const D3& p, std::pair<int, int> axes) {
  return {p[axes.first], p[axes.second]};
}

/// Segment (s0, s1) against the triangle t, all in t's plane (normal n, non-zero).
bool coplanarSegmentTriangle(const D3& s0, const D3& s1, const D3 t[3], const D3& n) {
  const auto axes = projectionAxes(n);
  const D2 a = project(s0, axes), b = project(s1, axes);
  const D2 q[3] = {project(t[0], axes), project(t[1], axes), project(t[2], axes)};
  for (int e = 0; e < 3; ++e)
    if (segmentsIntersect2(a, b, q[e], q[(e + 1) % 3])) return true;
  return pointInTriangle2(a, q);
}

/// Segment (s0, s1) against the triangle t of normal n (non-zero); o0 and o1 are the sides
/// of s0 and s1 with respect to t's plane.
bool segmentTriangle(const D3& s0, const D3& s1, int o0, int o1, const D3 t[3], const D3& n) {
  if (o0 == o1 && o0 != 0) return false;
  if (o0 == 0 && o1 == 0) return coplanarSegmentTriangle(s0, s1, t, n);
  if (o0 == 0 || o1 == 0) {
    // One end is on the plane (within the tolerance), so that end is where the segment meets
    // it. The line through the segment would not do: nearly parallel to the plane, it may
    // pass through the triangle far beyond the end (a cylinder's strip beside its neighbour).
    const auto axes = projectionAxes(n);
    const D2 q[3] = {project(t[0], axes), project(t[1], axes), project(t[2], axes)};
    return pointInTriangle2(project(o0 == 0 ? s0 : s1, axes), q);
  }
  // The segment crosses the plane; it meets the triangle when the directed line passes on the
  // same side of all three edges (Pluecker-style sign test).
  const int e0 = orient3(s0, s1, t[0], t[1]);
  const int e1 = orient3(s0, s1, t[1], t[2]);
  const int e2 = orient3(s0, s1, t[2], t[0]);
  const bool hasPos = e0 > 0 || e1 > 0 || e2 > 0, hasNeg = e0 < 0 || e1 < 0 || e2 < 0;
  return !(hasPos && hasNeg);
}

bool coplanarTriangles(const D3 a[3], const D3 b[3], const D3& n) {
  const auto axes = projectionAxes(n);
  const D2 p[3] = {project(a[0], axes), project(a[1], axes), project(a[2], axes)};
  const D2 q[3] = {project(b[0], axes), project(b[1], axes), project(b[2], axes)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (segmentsIntersect2(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3])) return true;
  // No edges cross: either one triangle holds the other or they are apart.
  return pointInTriangle2(p[0], q) || pointInTriangle2(q[0], p);
}

/// Edges of the zero-area triangle `seg` against the triangle t of normal n (non-zero).
bool degenerateAgainst(const D3 seg[3], const D3 t[3], const D3& n, double tolerance) {
  int o[3];
  for (int i = 0; i < 3; ++i)
    o[i] = side(n, t[0], seg[i], tolerance);
  for (int e = 0; e < 3; ++e)
    if (segmentTriangle(seg[e], seg[(e + 1) % 3], o[e], o[(e + 1) % 3], t, n)) return true;
  return false;
}

}  // namespace

bool trianglesIntersect(const glm::vec3& a0, const glm::vec3& a1, const glm::vec3& a2,
                        const glm::vec3& b0, const glm::vec3& b1, const glm::vec3& b2) {
  const D3 a[3] = {D3(a0), D3(a1), D3(a2)};
  const D3 b[3] = {D3(b0), D3(b1), D3(b2)};
  const D3 na = glm::cross(a[1] - a[0], a[2] - a[0]);
  const D3 nb = glm::cross(b[1] - b[0], b[2] - b[0]);
  const bool flatA = na == D3(0.0), flatB = nb == D3(0.0);
  if (flatA && flatB) return false;
  // A few float ulps of the largest coordinate.
  double scale = 0.0;
  for (int i = 0; i < 3; ++i)
    scale = std::max({scale, glm::length(a[i]), glm::length(b[i])});
  const double tolerance = 4.0 * 1.2e-7 * scale;
  if (flatA) return degenerateAgainst(a, b, nb, tolerance);
  if (flatB) return degenerateAgainst(b, a, na, tolerance);

  int sb[3], sa[3];
  for (int i = 0; i < 3; ++i) {
    sb[i] = side(na, a[0], b[i], tolerance);
    sa[i] = side(nb, b[0], a[i], tolerance);
  }
  // One triangle strictly on one side of the other's plane: apart.
  if (sb[0] == sb[1] && sb[1] == sb[2] && sb[0] != 0) return false;
  if (sa[0] == sa[1] && sa[1] == sa[2] && sa[0] != 0) return false;
  if (sb[0] == 0 && sb[1] == 0 && sb[2] == 0) return coplanarTriangles(a, b, na);
  // Not coplanar: the intersection, when there is one, is a segment whose ends lie on edges
  // of one triangle or the other, so some edge of one meets the other triangle.
  for (int e = 0; e < 3; ++e) {
    const int f = (e + 1) % 3;
    if (segmentTriangle(a[e], a[f], sa[e], sa[f], b, nb)) return true;
    if (segmentTriangle(b[e], b[f], sb[e], sb[f], a, na)) return true;
  }
  return false;
}

TriangleBvh::TriangleBvh(const std::vector<glm::vec3>& positions,
                         const std::vector<glm::uvec3>& triangles)
    : TriangleBvh(triangleBoxes(positions, triangles)) {}

TriangleBvh::TriangleBvh(std::vector<Box3> boxes) : boxes_(std::move(boxes)) {
  const size_t n = boxes_.size();
  std::vector<glm::vec3> centroids(n);
  for (size_t t = 0; t < n; ++t)
    centroids[t] = 0.5f * (boxes_[t].lo + boxes_[t].hi);
  order_.resize(n);
  for (size_t t = 0; t < n; ++t)
    order_[t] = static_cast<uint32_t>(t);
  if (n == 0) return;
  nodes_.reserve(2 * (n / kLeafSize + 1));
  nodes_.emplace_back();
  build(centroids);
}

void TriangleBvh::refit(std::vector<Box3> boxes) {
  if (boxes.size() != boxes_.size())
    throw std::invalid_argument("TriangleBvh::refit: one box per triangle of the tree");
  boxes_ = std::move(boxes);
  // Children come after their parent in nodes_: from the back, every child is done first.
  for (size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    node.box = Box3{};
    if (node.count > 0) {
      for (uint32_t k = node.first; k < node.first + node.count; ++k)
        node.box.grow(boxes_[order_[k]]);
    } else {
      node.box.grow(nodes_[node.first].box);
      node.box.grow(nodes_[node.first + 1].box);
    }
  }
}

std::vector<Box3> triangleBoxes(const std::vector<glm::vec3>& positions,
                                const std::vector<glm::uvec3>& triangles) {
  std::vector<Box3> boxes(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      boxes[t].grow(positions[triangles[t][k]]);
  return boxes;
}

void TriangleBvh::build(const std::vector<glm::vec3>& centroids) {
  // Median splits: the tree is balanced, at most about log2(n / kLeafSize) + 1 levels deep.
  struct Task {
    uint32_t node, begin, end;
  };
  std::vector<Task> stack{{0, 0, static_cast<uint32_t>(order_.size())}};
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    Box3 box, centres;
    for (uint32_t i = task.begin; i < task.end; ++i) {
      box.grow(boxes_[order_[i]]);
      centres.grow(centroids[order_[i]]);
    }
    nodes_[task.node].box = box;
    if (task.end - task.begin <= kLeafSize) {
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = task.end - task.begin;
      continue;
    }
    const glm::vec3 extent = centres.hi - centres.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    const uint32_t mid = task.begin + (task.end - task.begin) / 2;
    std::nth_element(order_.begin() + task.begin, order_.begin() + mid, order_.begin() + task.end,
                     [&](uint32_t l, uint32_t r) {
                       const float cl = centroids[l][axis], cr = centroids[r][axis];
                       return cl < cr || (cl == cr && l < r);
                     });
    const uint32_t left = static_cast<uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    stack.push_back({left + 1, mid, task.end});
    stack.push_back({left, task.begin, mid});
  }
}

void TriangleBvh::overlapping(const Box3& box, std::vector<uint32_t>& out) const {
  if (!nodes_.empty()) overlapping(0, box, out);
}

void TriangleBvh::overlapping(uint32_t root, const Box3& box, std::vector<uint32_t>& out) const {
  // The tree is balanced (median splits), so a depth-first stack of 64 never overflows.
  uint32_t stack[64];
  int top = 0;
  stack[top++] = root;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.overlaps(box)) continue;
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i)
        if (boxes_[order_[i]].overlaps(box)) out.push_back(order_[i]);
      continue;
    }
    stack[top++] = node.first + 1;
    stack[top++] = node.first;
  }
}

std::vector<TrianglePair> intersectingTrianglePairs(const std::vector<glm::vec3>& positions,
                                                    const std::vector<glm::uvec3>& triangles,
                                                    const std::vector<glm::uvec3>& topology) {
  return intersectingTrianglePairs(TriangleBvh(positions, triangles), positions, triangles,
                                   topology, std::vector<bool>(triangles.size(), true));
}

std::vector<TrianglePair> intersectingTrianglePairs(const TriangleBvh& bvh,
                                                    const std::vector<glm::vec3>& positions,
                                                    const std::vector<glm::uvec3>& triangles,
                                                    const std::vector<glm::uvec3>& topology,
                                                    const std::vector<bool>& tested) {
  if (tested.size() != triangles.size() || topology.size() != triangles.size() ||
      bvh.triangleCount() != triangles.size())
    throw std::invalid_argument("intersectingTrianglePairs: one row per triangle");
  using Node = TriangleBvh::Node;
  const std::vector<Node>& nodes = bvh.nodes_;
  const std::vector<uint32_t>& order = bvh.order_;
  if (nodes.empty()) return {};
  // Per node: its slots in order_ (a subtree's triangles are contiguous there) and how many of
  // its triangles are tested. Children come after their parent.
  std::vector<uint32_t> begin(nodes.size()), end(nodes.size()), live(nodes.size(), 0);
  for (size_t i = nodes.size(); i-- > 0;) {
    const Node& node = nodes[i];
    if (node.count > 0) {
      begin[i] = node.first;
      end[i] = node.first + node.count;
      for (uint32_t k = begin[i]; k < end[i]; ++k)
        live[i] += tested[order[k]] ? 1u : 0u;
    } else {
      begin[i] = begin[node.first];
      end[i] = end[node.first + 1];
      live[i] = live[node.first] + live[node.first + 1];
    }
  }
  // Whether triangles ti and tj intersect and share no vertex of `topology`.
  auto cross = [&](uint32_t ti, uint32_t tj) {
    if (!bvh.boxes_[ti].overlaps(bvh.boxes_[tj])) return false;
    const glm::uvec3& ta = topology[ti];
    const glm::uvec3& tb = topology[tj];
    for (int k = 0; k < 3; ++k)
      if (ta[k] == tb.x || ta[k] == tb.y || ta[k] == tb.z) return false;
    const glm::uvec3& ga = triangles[ti];
    const glm::uvec3& gb = triangles[tj];
    return trianglesIntersect(positions[ga.x], positions[ga.y], positions[ga.z], positions[gb.x],
                              positions[gb.y], positions[gb.z]);
  };
  // The tree against itself: a pair of nodes (a node with itself, for the pairs within it) is
  // worth a look when their boxes overlap and one of them holds a tested triangle. Each pair of
  // triangles lies under exactly one pair of leaves, so each is met once.
  using NodePair = std::pair<uint32_t, uint32_t>;
  auto worth = [&](uint32_t a, uint32_t b) {
    return (live[a] > 0 || live[b] > 0) && nodes[a].box.overlaps(nodes[b].box);
  };
  auto extent = [&](uint32_t a) {
    const glm::vec3 d = nodes[a].box.hi - nodes[a].box.lo;
    return d.x + d.y + d.z;
  };
  // Where few of a pair's triangles are tested, walking pairs of nodes visits many that hold
  // one tested triangle among untested ones: each tested triangle queries the other node's
  // subtree instead (a tested pair is reported from its lower index).
  auto sparse = [&](const NodePair& p) {
    const bool self = p.first == p.second;
    const uint32_t n = end[p.first] - begin[p.first] + (self ? 0 : end[p.second] - begin[p.second]);
    return 4 * (live[p.first] + (self ? 0 : live[p.second])) < n;
  };
  auto query = [&](uint32_t from, uint32_t into, bool self, std::vector<uint32_t>& candidates,
                   std::vector<TrianglePair>& local) {
    for (uint32_t k = begin[from]; k < end[from]; ++k) {
      const uint32_t ti = order[k];
      if (!tested[ti]) continue;
      candidates.clear();
      bvh.overlapping(into, bvh.boxes_[ti], candidates);
      for (const uint32_t tj : candidates) {
        if (tj == ti || (tested[tj] && (self ? tj < ti : from > into))) continue;
        if (cross(ti, tj)) local.emplace_back(std::min(ti, tj), std::max(ti, tj));
      }
    }
  };
  // The pairs one step down, or false for a pair of leaves.
  auto split = [&](const NodePair& p, std::vector<NodePair>& out) {
    const Node& a = nodes[p.first];
    const Node& b = nodes[p.second];
    if (p.first == p.second) {
      if (a.count > 0) return false;
      const uint32_t l = a.first, r = a.first + 1;
      if (live[l] > 0) out.emplace_back(l, l);
      if (live[r] > 0) out.emplace_back(r, r);
      if (worth(l, r)) out.emplace_back(l, r);
      return true;
    }
    if (a.count > 0 && b.count > 0) return false;
    const bool downA = b.count > 0 || (a.count == 0 && extent(p.first) >= extent(p.second));
    const uint32_t c = downA ? a.first : b.first, other = downA ? p.second : p.first;
    if (worth(c, other)) out.emplace_back(c, other);
    if (worth(c + 1, other)) out.emplace_back(c + 1, other);
    return true;
  };
  auto leaves = [&](const NodePair& p, std::vector<TrianglePair>& local) {
    const Node& a = nodes[p.first];
    const Node& b = nodes[p.second];
    for (uint32_t i = a.first; i < a.first + a.count; ++i)
      for (uint32_t j = p.first == p.second ? i + 1 : b.first; j < b.first + b.count; ++j) {
        const uint32_t ti = order[i], tj = order[j];
        if ((tested[ti] || tested[tj]) && cross(ti, tj))
          local.emplace_back(std::min(ti, tj), std::max(ti, tj));
      }
  };
  // Breadth first into enough tasks for the threads, then each task depth first.
  std::vector<NodePair> tasks, next;
  if (live[0] > 0) tasks.emplace_back(0u, 0u);
  for (bool grew = true; grew && tasks.size() < 1024;) {
    grew = false;
    next.clear();
    for (const NodePair& p : tasks)
      if (!sparse(p) && split(p, next))
        grew = true;
      else
        next.push_back(p);
    tasks.swap(next);
  }
  tbb::enumerable_thread_specific<std::vector<TrianglePair>> found;
  tbb::enumerable_thread_specific<std::vector<NodePair>> stacks;
  tbb::enumerable_thread_specific<std::vector<uint32_t>> scratch;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tasks.size(), 16),
                    [&](const tbb::blocked_range<size_t>& range) {
                      std::vector<TrianglePair>& local = found.local();
                      std::vector<NodePair>& stack = stacks.local();
                      std::vector<uint32_t>& candidates = scratch.local();
                      for (size_t t = range.begin(); t != range.end(); ++t) {
                        stack.assign(1, tasks[t]);
                        while (!stack.empty()) {
                          const NodePair p = stack.back();
                          stack.pop_back();
                          if (sparse(p)) {
                            query(p.first, p.second, p.first == p.second, candidates, local);
                            if (p.first != p.second)
                              query(p.second, p.first, false, candidates, local);
                          } else if (!split(p, stack)) {
                            leaves(p, local);
                          }
                        }
                      }
                    });
  std::vector<TrianglePair> pairs;
  for (const std::vector<TrianglePair>& local : found)
    pairs.insert(pairs.end(), local.begin(), local.end());
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace isoskin
