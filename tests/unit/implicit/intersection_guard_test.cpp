#include "isoskin/implicit/intersection_guard.h"

#include <gtest/gtest.h>

#include "two_sheets.h"

namespace isoskin {
namespace {

constexpr double kNoLimit = 1e9;  // no spike limit

using test::twoSheets;

// The base skinning of the two sheets: their rest shape.
std::vector<glm::dvec3> baseSkin() {
  return test::twoSheetsRest();
}

TEST(IntersectionGuard, FindsTheCornersOfPairsThatCrossNowButNotAtRest) {
  IntersectionGuard guard(twoSheets());
  std::vector<glm::dvec3> p = baseSkin();
  EXPECT_EQ(guard.crossingVertices(p), std::vector<bool>(6, false));
  p[3].z = -0.5;  // B's corner through A
  EXPECT_EQ(guard.crossingVertices(p), std::vector<bool>(6, true));
  // Only the pairs with a triangle of a marked vertex: B's vertex 4 finds the pair, and with
  // it every corner; nothing marked finds nothing.
  std::vector<bool> of(6, false);
  EXPECT_EQ(guard.crossingVertices(p, &of), std::vector<bool>(6, false));
  of[4] = true;
  EXPECT_EQ(guard.crossingVertices(p, &of), std::vector<bool>(6, true));

  // Sheets that already cross at rest are the model's, not a crossing.
  RestMesh crossed = twoSheets();
  crossed.positions[3].z = -0.5f;
  IntersectionGuard atRest(crossed);
  EXPECT_EQ(atRest.crossingVertices(p), std::vector<bool>(6, false));
}

TEST(NewCrossings, StillCrossingRetestsThePairsWithACornerThatMoved) {
  NewCrossings crossings(twoSheets());
  std::vector<glm::dvec3> before = baseSkin();
  before[3].z = -0.5;  // B's corner through A
  const std::vector<glm::vec3> at(before.begin(), before.end());
  const std::vector<TrianglePair> pairs = crossings.find(at, {});
  ASSERT_EQ(pairs.size(), 1u);
  std::vector<glm::dvec3> now = before;
  now[3].z = -0.2;  // moved, still through
  EXPECT_EQ(crossings.stillCrossing(pairs, before, now), pairs);
  now[3].z = 0.01;  // back above A
  EXPECT_TRUE(crossings.stillCrossing(pairs, before, now).empty());
  // A pair none of whose corners moved is taken as crossing still, untested: the caller's
  // `before` is where it crossed.
  EXPECT_EQ(crossings.stillCrossing(pairs, baseSkin(), baseSkin()), pairs);
}

TEST(IntersectionGuard, TakesBackTheCorrectionUntilTheSheetsNoLongerCross) {
  IntersectionGuard guard(twoSheets());
  const std::vector<glm::dvec3> base = baseSkin();
  std::vector<glm::dvec3> p = base;
  p[3].z = -0.5;  // the correction pushed B's corner through A
  std::vector<bool> guarded(6, false);
  // Halved four times: -0.55 -> -0.275 -> -0.1375 -> -0.06875 -> -0.034375, above A at last.
  EXPECT_EQ(guard.apply(base, nullptr, std::vector<bool>(6, false), 4, kNoLimit, p, guarded), 4);
  EXPECT_NEAR(p[3].z, 0.05 - 0.55 / 16.0, 1e-12);
  for (size_t w : {0, 1, 2, 4, 5})
    EXPECT_EQ(p[w], base[w]) << w;
  EXPECT_EQ(guarded, std::vector<bool>({false, false, false, true, false, false}));

  std::vector<glm::dvec3> q = base;
  q[3].z = -0.5;
  std::vector<bool> again(6, false);
  guard.apply(base, nullptr, std::vector<bool>(6, false), 2, kNoLimit, q,
              again);  // then undone
  EXPECT_EQ(q[3], base[3]);
}

TEST(IntersectionGuard, MovesWhatPressedIntoAContactNotTheContact) {
  IntersectionGuard guard(twoSheets());
  const std::vector<glm::dvec3> base = baseSkin();
  std::vector<glm::dvec3> p = base;
  p[0].z = 0.01;  // A's corner went to a contact surface (held)
  p[3].z = -0.5;
  std::vector<bool> held(6, false), guarded(6, false);
  held[0] = true;
  guard.apply(base, nullptr, held, 0, kNoLimit, p, guarded);
  EXPECT_EQ(p[0].z, 0.01);
  EXPECT_EQ(p[3], base[3]);
}

TEST(IntersectionGuard, LeavesTheBaseSkinningsOwnCrossingsAndUncrossedSkinAlone) {
  IntersectionGuard guard(twoSheets());
  std::vector<glm::dvec3> base = baseSkin();
  base[3].z = -0.2;  // the base already crosses
  std::vector<glm::dvec3> p = base;
  p[3].z = -0.4;
  p[4].x = 0.3;
  std::vector<bool> guarded(6, false);
  EXPECT_EQ(guard.apply(base, nullptr, std::vector<bool>(6, false), 3, kNoLimit, p, guarded), 0);
  EXPECT_EQ(p[3].z, -0.4);
  EXPECT_EQ(guarded, std::vector<bool>(6, false));
  EXPECT_THROW(guard.apply(base, nullptr, std::vector<bool>(5, false), 3, kNoLimit, p, guarded),
               std::invalid_argument);
}

// A third sheet C, far away in the base skinning, was corrected to just above B's corner: taking
// the corner back would cross C.
TEST(IntersectionGuard, TakingSkinBackSpreadsToSkinItWouldCross) {
  RestMesh m = twoSheets();
  std::vector<glm::dvec3> base = baseSkin();
  for (const glm::dvec3& q : {glm::dvec3(5, 5, 5), glm::dvec3(6, 5, 5), glm::dvec3(5, 6, 5)}) {
    base.push_back(q);
    m.positions.push_back(glm::vec3(q));
  }
  m.triangles.push_back({6, 7, 8});
  std::vector<glm::dvec3> corrected = base;
  corrected[3].z = -0.5;
  corrected[6] = {-0.005, -0.005, 0.06};
  corrected[7] = {0.005, -0.005, 0.06};
  corrected[8] = {0.0, 0.005, 0.06};
  const std::vector<bool> held(9, false);

  IntersectionGuard guard(m);
  std::vector<glm::dvec3> p = corrected;
  std::vector<bool> guarded(9, false);
  guard.apply(base, nullptr, held, 0, kNoLimit, p, guarded);  // the corner, then C, go back
  EXPECT_EQ(p, base);

  // Pinned (its base entry is where it is), C stays; the corner still goes back, and the
  // crossing that makes with C is allowed (at that base they cross).
  std::vector<glm::dvec3> pinned = base;
  for (size_t w = 6; w < 9; ++w)
    pinned[w] = corrected[w];
  p = corrected;
  guard.apply(pinned, nullptr, held, 0, kNoLimit, p, guarded);
  EXPECT_EQ(p[6], corrected[6]);
  EXPECT_EQ(p[3], base[3]);
}

}  // namespace
}  // namespace isoskin

namespace isoskin {
namespace {

// Sheet A, flat: triangle (0, 1, 3) and, across edge 0-1, triangle (0, 2, 1), whose edge 1-2 is
// short (0.1); with its one-rings. Sheet B (4..6): a steep triangle whose top corner lies 0.03
// under (0, 1, 3) only.
const std::vector<glm::dvec3> kShortEdgeBase = {
    {0, 0, 0},           {1, 0, 0},       {1, 0.1, 0},    {1, -1, 0},
    {0.95, -0.4, -0.03}, {1.1, -0.5, -1}, {0.8, -0.3, -1}};

RestMesh shortEdgeSheets() {
  RestMesh m;
  for (const glm::dvec3& p : kShortEdgeBase)
    m.positions.push_back(glm::vec3(p));
  m.triangles = {{0, 1, 3}, {0, 2, 1}, {4, 5, 6}};
  const std::vector<std::vector<uint32_t>> rings = {{1, 2, 3}, {0, 2, 3}, {0, 1}, {0, 1},
                                                    {5, 6},    {4, 6},    {4, 5}};
  m.neighbours.offsets = {0};
  for (const std::vector<uint32_t>& r : rings) {
    m.neighbours.ids.insert(m.neighbours.ids.end(), r.begin(), r.end());
    m.neighbours.offsets.push_back(static_cast<uint32_t>(m.neighbours.ids.size()));
  }
  return m;
}

std::vector<glm::dvec3> guardedShortEdge(const std::vector<glm::dvec3>& corrected, int halvings,
                                         double limit) {
  IntersectionGuard guard(shortEdgeSheets());
  std::vector<glm::dvec3> p = corrected;
  std::vector<bool> moved(p.size(), false);
  guard.apply(kShortEdgeBase, nullptr, std::vector<bool>(p.size(), false), halvings, limit, p,
              moved);
  return p;
}

TEST(IntersectionGuard, ANeighbourLeftCorrectedBesideAVertexTakenBackGoesBackToo) {
  const std::vector<glm::dvec3>& base = kShortEdgeBase;
  // The correction lowers the short edge's ends by 0.1: (0, 1, 3) then crosses B's corner.
  std::vector<glm::dvec3> corrected = base;
  corrected[1].z = corrected[2].z = -0.1;
  auto guarded = [&](double limit) { return guardedShortEdge(corrected, 0, limit); };
  // Without a limit only vertex 1 goes back: edge 1-2 is then 1.41 times its rest length.
  const std::vector<glm::dvec3> loose = guarded(kNoLimit);
  EXPECT_EQ(loose[1], base[1]);
  EXPECT_EQ(loose[2], corrected[2]);
  const std::vector<glm::dvec3> held = guarded(0.3);
  EXPECT_EQ(held[1], base[1]);
  EXPECT_EQ(held[2], base[2]);
  EXPECT_EQ(held[0], base[0]);
  EXPECT_EQ(held[3], base[3]);
}

TEST(IntersectionGuard, ASpikeIsHalvedUntilItsEdgeIsWithinTheLimit) {
  // Vertex 2 alone corrected 0.1 up: nothing crosses, but edge 1-2 is 1.41 times its length.
  std::vector<glm::dvec3> corrected = kShortEdgeBase;
  corrected[2].z = 0.1;
  EXPECT_EQ(guardedShortEdge(corrected, 3, kNoLimit), corrected);
  // Halved once: 0.05 up, the edge 1.12 times its length.
  const std::vector<glm::dvec3> p = guardedShortEdge(corrected, 3, 0.3);
  EXPECT_DOUBLE_EQ(p[2].z, 0.05);
  for (size_t w : {0, 1, 3, 4, 5, 6})
    EXPECT_EQ(p[w], kShortEdgeBase[w]) << w;
}

}  // namespace
}  // namespace isoskin
