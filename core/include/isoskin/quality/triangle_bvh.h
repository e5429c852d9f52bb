#pragma once
// An axis-aligned bounding-box hierarchy over triangles, a triangle-triangle intersection
// test, and the intersecting pairs of a triangle mesh (used by the quality metrics).

#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace isoskin {

/// A closed axis-aligned box [lo, hi]. An empty box has lo > hi on every axis.
struct Box3 {
  glm::vec3 lo{1e30f};
  glm::vec3 hi{-1e30f};

  void grow(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void grow(const Box3& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  /// Closed overlap: boxes that only touch overlap.
  bool overlaps(const Box3& b) const {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
           b.lo.z <= hi.z;
  }
};

/// A pair of triangle indices, first < second.
using TrianglePair = std::pair<uint32_t, uint32_t>;

/// A binary AABB tree over the triangles of a mesh, built by median splits of the triangles'
/// centroids along the widest axis (leaves hold at most 4 triangles). The tree copies the
/// triangles' boxes; it does not keep references to the inputs.
class TriangleBvh {
 public:
  TriangleBvh() = default;
  /// `positions`: vertex positions (any frame; the tree works in the same one).
  /// `triangles`: indices into `positions`, one row per triangle.
  TriangleBvh(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles);
  /// From one box per triangle (triangleBoxes, or boxes that hold a triangle over a motion).
  explicit TriangleBvh(std::vector<Box3> boxes);

  /// Keeps the tree's splits and takes new boxes, one per triangle in input order (the same
  /// triangles moved: a posed mesh refits the tree of its rest pose in linear time).
  void refit(std::vector<Box3> boxes);

  size_t triangleCount() const { return boxes_.size(); }
  /// The box of triangle `t` (input order).
  const Box3& triangleBox(uint32_t t) const { return boxes_[t]; }
  /// The box of every triangle; empty tree: an empty box.
  Box3 bounds() const { return nodes_.empty() ? Box3{} : nodes_.front().box; }

  /// Appends to `out` the triangles (input indices) whose boxes overlap `box` (closed test),
  /// in the tree's order (deterministic for a given input).
  void overlapping(const Box3& box, std::vector<uint32_t>& out) const;

 private:
  // Walks the tree against itself.
  friend std::vector<TrianglePair> intersectingTrianglePairs(const TriangleBvh&,
                                                             const std::vector<glm::vec3>&,
                                                             const std::vector<glm::uvec3>&,
                                                             const std::vector<glm::uvec3>&,
                                                             const std::vector<bool>&);
  // overlapping(), under node `node` only.
  void overlapping(uint32_t node, const Box3& box, std::vector<uint32_t>& out) const;
  struct Node {
    Box3 box;
    uint32_t first = 0;  // leaf: first slot in order_; inner: index of the left child
    uint32_t count = 0;  // leaf: number of triangles (> 0); inner: 0 (right child = left + 1)
  };
  void build(const std::vector<glm::vec3>& centroids);

  std::vector<Box3> boxes_;      // per input triangle
  std::vector<uint32_t> order_;  // triangle indices, grouped by leaf
  std::vector<Node> nodes_;      // nodes_[0] is the root
};

/// The box of each triangle (one per row of `triangles`, indices into `positions`).
std::vector<Box3> triangleBoxes(const std::vector<glm::vec3>& positions,
                                const std::vector<glm::uvec3>& triangles);

/// Whether the closed triangles (a0, a1, a2) and (b0, b1, b2) share at least one point.
/// Touching (a vertex on the other triangle, edges that cross, a shared vertex) counts as
/// intersecting; coplanar triangles are tested in the plane. Decisions come from the signs of
/// orientation determinants evaluated in double precision (not exact arithmetic: results for
/// configurations within rounding of a degenerate one may go either way, but never crash).
/// A zero-area triangle acts as its edges (segments); two zero-area triangles never intersect.
bool trianglesIntersect(const glm::vec3& a0, const glm::vec3& a1, const glm::vec3& a2,
                        const glm::vec3& b0, const glm::vec3& b1, const glm::vec3& b2);

/// Every pair of triangles of the mesh that intersect (trianglesIntersect) and share no vertex
/// of `topology`. `triangles` index `positions` (the geometry tested); `topology` holds the
/// same triangles, row for row, re-indexed to the ids that count as shared vertices (welded
/// ids, so seam duplicates count as shared). Pass `triangles` again when there is no welding.
/// Runs in parallel (TBB); the result is sorted, so it does not depend on scheduling.
std::vector<TrianglePair> intersectingTrianglePairs(const std::vector<glm::vec3>& positions,
                                                    const std::vector<glm::uvec3>& triangles,
                                                    const std::vector<glm::uvec3>& topology);

/// The same, restricted to the pairs with at least one triangle t for which `tested[t]` is true
/// (one entry per triangle): what a change of the tested triangles alone can have made. `bvh`
/// holds the triangles' boxes at `positions`, or boxes that contain them: a tree built once
/// serves every state of a motion inside its boxes.
std::vector<TrianglePair> intersectingTrianglePairs(const TriangleBvh& bvh,
                                                    const std::vector<glm::vec3>& positions,
                                                    const std::vector<glm::uvec3>& triangles,
                                                    const std::vector<glm::uvec3>& topology,
                                                    const std::vector<bool>& tested);

}  // namespace isoskin
