#include "isoskin/quality/triangle_bvh.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

using V = glm::vec3;

struct Tri {
  V a, b, c;
};

/// Tests both argument orders and every rotation and reflection of both vertex orders: the
/// answer must not depend on how the triangles are written.
bool intersectAllOrders(const Tri& s, const Tri& t) {
  const V sv[3] = {s.a, s.b, s.c}, tv[3] = {t.a, t.b, t.c};
  const bool first = trianglesIntersect(s.a, s.b, s.c, t.a, t.b, t.c);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int flip = 0; flip < 4; ++flip) {
        const int ds = flip & 1 ? 2 : 1, dt = flip & 2 ? 2 : 1;
        const V p0 = sv[i], p1 = sv[(i + ds) % 3], p2 = sv[(i + 2 * ds) % 3];
        const V q0 = tv[j], q1 = tv[(j + dt) % 3], q2 = tv[(j + 2 * dt) % 3];
        EXPECT_EQ(trianglesIntersect(p0, p1, p2, q0, q1, q2), first) << i << j << flip;
        EXPECT_EQ(trianglesIntersect(q0, q1, q2, p0, p1, p2), first) << i << j << flip;
      }
  return first;
}

Tri moved(const Tri& t, const glm::mat4& m) {
  auto f = [&](const V& p) { return V(m * glm::vec4(p, 1.0f)); };
  return {f(t.a), f(t.b), f(t.c)};
}

// The reference triangle in the z = 0 plane: x >= 0, y >= 0, x + y <= 2.
const Tri kBase{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};

TEST(TriTri, PiercingTrianglesIntersect) {
  // An edge of the second goes through the first's interior at (0.5, 0.5, 0).
  EXPECT_TRUE(intersectAllOrders(kBase, {{0.5f, 0.5f, -1}, {0.5f, 0.5f, 1}, {0.5f, -2, 0}}));
  // Chain links: an edge of each passes through the other, no vertex on either.
  EXPECT_TRUE(intersectAllOrders(kBase, {{0.5f, -1, -1}, {0.5f, -1, 1}, {0.5f, 1, -0.5f}}));
  // Only the first's edges pierce the second, which spans it.
  EXPECT_TRUE(intersectAllOrders(kBase, {{0.5f, -1, -1}, {0.5f, -1, 1}, {0.5f, 3, 0}}));
}

TEST(TriTri, SeparatedAndNearMissesDoNot) {
  // Entirely on one side of the plane, 0.01 away: close but disjoint.
  EXPECT_FALSE(intersectAllOrders(kBase, {{0.5f, 0.5f, 0.01f}, {0.5f, 0.5f, 1}, {0.5f, -2, 1}}));
  // Crosses the plane just outside the hypotenuse x + y = 2; the boxes overlap.
  EXPECT_FALSE(intersectAllOrders(kBase, {{1.2f, 1.2f, -1}, {1.2f, 1.2f, 1}, {1.5f, 1.5f, 0}}));
  // Crosses the plane, its line through the plane well outside the first triangle.
  EXPECT_FALSE(intersectAllOrders(kBase, {{3, 3, -1}, {3, 3, 1}, {-1, 5, 0}}));
  // Parallel planes.
  EXPECT_FALSE(intersectAllOrders(kBase, {{0, 0, 1e-4f}, {2, 0, 1e-4f}, {0, 2, 1e-4f}}));
}

TEST(TriTri, AnEdgeAlongThePlaneEndingOnItIsNoCrossing) {
  // Two strips of the arm's cylinder a quad apart, as a correction left them: the first's
  // vertical edge (z 3.375 to 3.5) ends within rounding of the second's nearly vertical plane,
  // and its line runs on through the second's vertex at z 3.625. Exact rational arithmetic puts
  // the triangles 1.4e-6 to 0.035 apart; a line test through the snapped end called it a hit.
  const Tri a = {V(-0.923879623f, 0.382683277f, 3.375f),
                 glm::vec3(-0.983805716f, 0.195193231f, 3.499755383f),
                 glm::vec3(-0.923879623f, 0.382683277f, 3.5f)};
  const Tri b = {V(-0.831469655f, 0.555570185f, 3.5f),
                 glm::vec3(-0.923879623f, 0.382683277f, 3.625f),
                 glm::vec3(-0.831468463f, 0.555569470f, 3.625f)};
  EXPECT_FALSE(intersectAllOrders(a, b));
  // The same edge reaching into the second triangle's span does cross it.
  Tri c = a;
  c.c.z = 3.7f;
  c.a.z = 3.6f;
  EXPECT_TRUE(intersectAllOrders(c, b));
}

TEST(TriTri, TouchingCounts) {
  // A vertex of the second on the first's interior.
  EXPECT_TRUE(intersectAllOrders(kBase, {{0.5f, 0.5f, 0}, {0.5f, 0.5f, 1}, {1, 0.5f, 1}}));
  // A vertex of the second on the first's edge.
  EXPECT_TRUE(intersectAllOrders(kBase, {{1, 0, 0}, {1, -1, 1}, {1, 1, 1}}));
  // A shared vertex (the metrics exclude such pairs by topology, not here).
  EXPECT_TRUE(intersectAllOrders(kBase, {{2, 0, 0}, {3, 0, 1}, {3, 1, 1}}));
}

TEST(TriTri, CoplanarTriangles) {
  // Overlapping with crossing edges.
  EXPECT_TRUE(intersectAllOrders(kBase, {{0.5f, 0.5f, 0}, {3, 0.5f, 0}, {0.5f, 3, 0}}));
  // One inside the other, no edges crossing.
  EXPECT_TRUE(intersectAllOrders(kBase, {{0.2f, 0.2f, 0}, {0.8f, 0.2f, 0}, {0.2f, 0.8f, 0}}));
  // Apart beyond the hypotenuse.
  EXPECT_FALSE(intersectAllOrders(kBase, {{1.5f, 1.5f, 0}, {3, 1.5f, 0}, {1.5f, 3, 0}}));
  // Apart across an edge's line, with overlapping boxes.
  EXPECT_FALSE(intersectAllOrders(kBase, {{1.1f, 1.1f, 0}, {2, 2, 0}, {1.1f, 2, 0}}));
  // Touching at a vertex.
  EXPECT_TRUE(intersectAllOrders(kBase, {{2, 0, 0}, {3, 0, 0}, {3, 1, 0}}));
}

TEST(TriTri, ZeroAreaTrianglesActAsSegments) {
  const Tri needle{{0.5f, 0.5f, -1}, {0.5f, 0.5f, 1}, {0.5f, 0.5f, 0.25f}};
  EXPECT_TRUE(intersectAllOrders(kBase, needle));
  const Tri outside{{3, 0.5f, -1}, {3, 0.5f, 1}, {3, 0.5f, 0}};
  EXPECT_FALSE(intersectAllOrders(kBase, outside));
  const Tri point{{0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}};
  EXPECT_TRUE(intersectAllOrders(kBase, point));
  // Two segments: never (documented).
  EXPECT_FALSE(trianglesIntersect(needle.a, needle.b, needle.c, needle.a, needle.b, needle.c));
}

TEST(TriTri, RigidMotionKeepsClearCutAnswers) {
  const std::vector<std::pair<Tri, bool>> cases = {
      {{{0.5f, 0.5f, -1}, {0.5f, 0.5f, 1}, {0.5f, -2, 0}}, true},
      {{{0.5f, -1, -1}, {0.5f, -1, 1}, {0.5f, 1, -0.5f}}, true},
      {{{0.5f, 0.5f, 0.05f}, {0.5f, 0.5f, 1}, {0.5f, -2, 1}}, false},
      {{{1.2f, 1.2f, -1}, {1.2f, 1.2f, 1}, {1.5f, 1.5f, 0}}, false},
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int k = 0; k < 50; ++k) {
    const glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + 1e-3f);
    const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), 10.0f * V(u(rng), u(rng), 0)),
                                    3.0f * u(rng), axis);
    for (const auto& [tri, expected] : cases) {
      const Tri s = moved(kBase, m), t = moved(tri, m);
      EXPECT_EQ(trianglesIntersect(s.a, s.b, s.c, t.a, t.b, t.c), expected) << k;
    }
  }
}

/// A random soup of small triangles in the unit cube.
void randomSoup(int count, unsigned seed, std::vector<V>& pos, std::vector<glm::uvec3>& tris) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f), d(-0.08f, 0.08f);
  for (int t = 0; t < count; ++t) {
    const V c(u(rng), u(rng), u(rng));
    const uint32_t base = static_cast<uint32_t>(pos.size());
    for (int k = 0; k < 3; ++k)
      pos.push_back(c + V(d(rng), d(rng), d(rng)));
    tris.emplace_back(base, base + 1, base + 2);
  }
}

TEST(TriangleBvh, OverlapQueriesMatchBruteForce) {
  std::vector<V> pos;
  std::vector<glm::uvec3> tris;
  randomSoup(700, 3, pos, tris);
  const TriangleBvh bvh(pos, tris);
  ASSERT_EQ(bvh.triangleCount(), tris.size());
  const Box3 all = bvh.bounds();
  for (const glm::uvec3& t : tris)
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(all.lo.x, pos[t[k]].x);
      EXPECT_GE(all.hi.z, pos[t[k]].z);
    }
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f), s(0.0f, 0.3f);
  for (int q = 0; q < 200; ++q) {
    Box3 box;
    box.grow(V(u(rng), u(rng), u(rng)));
    box.grow(box.lo + V(s(rng), s(rng), s(rng)));
    std::vector<uint32_t> got;
    bvh.overlapping(box, got);
    std::sort(got.begin(), got.end());
    std::vector<uint32_t> expected;
    for (uint32_t t = 0; t < tris.size(); ++t)
      if (bvh.triangleBox(t).overlaps(box)) expected.push_back(t);
    EXPECT_EQ(got, expected) << "query " << q;
  }
  const TriangleBvh empty({}, {});
  std::vector<uint32_t> none;
  empty.overlapping(all, none);
  EXPECT_TRUE(none.empty());
}

TEST(TriangleBvh, IntersectingPairsMatchBruteForceAndAreDeterministic) {
  std::vector<V> pos;
  std::vector<glm::uvec3> tris;
  randomSoup(600, 5, pos, tris);
  std::vector<TrianglePair> expected;
  for (uint32_t i = 0; i < tris.size(); ++i)
    for (uint32_t j = i + 1; j < tris.size(); ++j) {
      const glm::uvec3 &a = tris[i], &b = tris[j];
      if (trianglesIntersect(pos[a.x], pos[a.y], pos[a.z], pos[b.x], pos[b.y], pos[b.z]))
        expected.emplace_back(i, j);
    }
  const std::vector<TrianglePair> got = intersectingTrianglePairs(pos, tris, tris);
  EXPECT_GT(expected.size(), 50u);  // the soup is dense enough to test something
  EXPECT_EQ(got, expected);
  EXPECT_EQ(intersectingTrianglePairs(pos, tris, tris), got);
  std::printf("random soup: %zu intersecting pairs of %zu triangles\n", got.size(), tris.size());
}

TEST(TriangleBvh, PairsOfTestedTrianglesMatchBruteForce) {
  // The tree is walked against itself, and where few triangles are tested each tested one
  // queries the tree: every mix of the two must find each pair with a tested triangle once.
  std::vector<V> pos;
  std::vector<glm::uvec3> tris;
  randomSoup(600, 5, pos, tris);
  const TriangleBvh bvh(pos, tris);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (const float share : {1.0f, 0.6f, 0.3f, 0.1f, 0.02f, 0.0f})
    for (const bool clustered : {false, true}) {
      // Clustered: the triangles in a slab of x (a region of skin), else scattered at random.
      std::vector<bool> tested(tris.size());
      for (size_t t = 0; t < tris.size(); ++t)
        tested[t] = clustered ? pos[tris[t].x].x < share : u(rng) < share;
      std::vector<TrianglePair> expected;
      for (uint32_t i = 0; i < tris.size(); ++i)
        for (uint32_t j = i + 1; j < tris.size(); ++j) {
          const glm::uvec3 &a = tris[i], &b = tris[j];
          if ((tested[i] || tested[j]) &&
              trianglesIntersect(pos[a.x], pos[a.y], pos[a.z], pos[b.x], pos[b.y], pos[b.z]))
            expected.emplace_back(i, j);
        }
      EXPECT_EQ(intersectingTrianglePairs(bvh, pos, tris, tris, tested), expected)
          << "share " << share << (clustered ? " clustered" : " scattered");
      if (share >= 0.3f) {
        EXPECT_GT(expected.size(), 10u);
      }
    }
}

TEST(TriangleBvh, PairsSharingAVertexOfTheTopologyAreExcluded) {
  // Two triangles that cross through each other and share vertex 0.
  const std::vector<V> pos = {{0, 0, 0},  {2, 0, 0},       {0, 2, 0},
                              {1, 1, -1}, {0.2f, 0.2f, 1}, {0, 0, 0}};
  const std::vector<glm::uvec3> shared = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_TRUE(intersectingTrianglePairs(pos, shared, shared).empty());
  // The same geometry through a duplicate of vertex 0 (a seam): excluded only when the
  // topology welds the duplicate to the original.
  const std::vector<glm::uvec3> seam = {{0, 1, 2}, {5, 3, 4}};
  EXPECT_EQ(intersectingTrianglePairs(pos, seam, seam), (std::vector<TrianglePair>{{0, 1}}));
  EXPECT_TRUE(intersectingTrianglePairs(pos, seam, shared).empty());
}

TEST(TriangleBvh, RigidlyTurnedPrismStripsDoNotIntersect) {
  // The default arm is a 32-gon prism: the triangles of one side strip are coplanar. Turned
  // rigidly, float rounding leaves them within an ulp of each other's planes, which must read
  // as coplanar (and apart), not as crossing.
  const Rig arm = makeArmRig();
  for (const float degrees : {30.0f, 120.0f, 200.0f}) {
    const glm::mat4 m = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(1, 0.3f, 0));
    std::vector<V> turned;
    for (const V& p : arm.restPositions)
      turned.emplace_back(m * glm::vec4(p + V(0.1f, 0.2f, 0.3f), 1.0f));
    EXPECT_TRUE(intersectingTrianglePairs(turned, arm.triangles, arm.triangles).empty())
        << degrees << " degrees";
  }
}

}  // namespace
}  // namespace isoskin
