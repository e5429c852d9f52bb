#include "isoskin/implicit/crossing_push.h"

#include <gtest/gtest.h>

#include "two_sheets.h"

namespace isoskin {
namespace {

constexpr double kNoLimit = 1e9;  // no spike limit

std::vector<glm::dvec3> restSkin() {
  return test::twoSheetsRest();
}

// The two sheets with their one-rings (each triangle's other two corners), for the edge rule.
RestMesh twoSheets() {
  RestMesh m = test::twoSheets();
  m.neighbours.offsets = {0, 2, 4, 6, 8, 10, 12};
  m.neighbours.ids = {1, 2, 0, 2, 0, 1, 4, 5, 3, 5, 3, 4};
  return m;
}

SkinBinding binding(const std::vector<bool>& rigid) {
  SkinBinding b;
  b.iso.assign(6, 0.5);
  b.radius.assign(6, 1.0);
  b.rigid = rigid;
  return b;
}

struct Push {
  int rounds = 0;
  std::vector<glm::dvec3> p;
  std::vector<bool> guarded = std::vector<bool>(6, false), pushed = std::vector<bool>(6, false);
};

// Pushes `posed` apart with `params`, the base skinning being `posed` itself.
Push push(const std::vector<glm::dvec3>& posed, const std::vector<bool>& rigid,
          const CorrectionParams& params = {}) {
  IntersectionGuard guard(twoSheets());
  Push out;
  out.p = posed;
  out.rounds = pushCrossingsApart(restSkin(), binding(rigid), params, posed, kNoLimit, guard,
                                  std::vector<bool>(6, false), out.p, out.guarded, out.pushed);
  return out;
}

TEST(CrossingPush, PutsACornerThroughARigidSheetBackOnItsRestSide) {
  // B's lowest corner went through A; A cannot move, so the corner goes all the way back along
  // A's normal, to contact_gap r above it, in one round, and nothing crosses any more.
  std::vector<glm::dvec3> posed = restSkin();
  posed[3] = {0.1, 0.05, -0.3};
  const CorrectionParams params;
  const Push r = push(posed, {true, true, true, false, false, false}, params);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_DOUBLE_EQ(r.p[3].x, 0.1);
  EXPECT_DOUBLE_EQ(r.p[3].y, 0.05);
  EXPECT_NEAR(r.p[3].z, params.contactGap * 1.0, 1e-12);
  for (size_t w : {0, 1, 2, 4, 5})
    EXPECT_EQ(r.p[w], posed[w]) << w;
  EXPECT_EQ(r.pushed, std::vector<bool>({false, false, false, true, false, false}));
  IntersectionGuard guard(twoSheets());
  EXPECT_TRUE(guard.crossingPairs(r.p).empty());
}

TEST(CrossingPush, NeverMovesRigidSkin) {
  std::vector<glm::dvec3> posed = restSkin();
  posed[3].z = -0.3;
  const Push r = push(posed, std::vector<bool>(6, true));
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.p, posed);
}

TEST(CrossingPush, GoesTheWholeWayWhereTheOtherTriangleIsOnItsRestSide) {
  // A can move, but none of its corners is through B's plane: B's corner goes all the way.
  std::vector<glm::dvec3> posed = restSkin();
  posed[3] = {0.1, 0.05, -0.3};
  const CorrectionParams params;
  const Push r = push(posed, std::vector<bool>(6, false), params);
  EXPECT_NEAR(r.p[3].z, params.contactGap, 1e-12);
  for (size_t w : {0, 1, 2, 4, 5})
    EXPECT_EQ(r.p[w], posed[w]) << w;
}

TEST(CrossingPush, SplitsTheWayWhereBothTrianglesWentThroughEachOther) {
  // B's corner 3 through A's plane and A's corner 0 through B's: in a round each goes half its
  // way (A stays in the plane z = 0, so corner 3 rises by half of 0.3 + contact_gap). Corner 0
  // going back barely moves A's plane under corner 3, so each round halves what is left of
  // corner 3's way: parted in the fifth.
  std::vector<glm::dvec3> posed = restSkin();
  posed[3] = {0.1, 0.05, -0.3};
  posed[0] = {-1.0, 0.5, 0.0};
  IntersectionGuard guard(twoSheets());
  ASSERT_FALSE(guard.crossingPairs(posed).empty());
  CorrectionParams one;
  one.crossingPushRounds = 1;
  const Push first = push(posed, std::vector<bool>(6, false), one);
  EXPECT_EQ(first.rounds, 1);
  EXPECT_NEAR(first.p[3].z, -0.3 + 0.5 * (0.3 + one.contactGap), 1e-12);
  EXPECT_TRUE(first.pushed[0]);
  CorrectionParams eight;
  eight.crossingPushRounds = 8;
  const Push all = push(posed, std::vector<bool>(6, false), eight);
  EXPECT_EQ(all.rounds, 5);
  EXPECT_TRUE(guard.crossingPairs(all.p).empty());
}

TEST(CrossingPush, KeepsNoPushThatStretchesTheSkinPastTheLimit) {
  // B went through A whole (moved down by 0.35, no edge changed); pushing its lowest corner
  // back alone would squeeze its two edges by about a third, far past crossing_push_stretch
  // (0.02) over the base skinning's distortion (0): nothing is kept. With a limit of 1 it is.
  std::vector<glm::dvec3> posed = restSkin();
  for (size_t w : {3, 4, 5})
    posed[w].z -= 0.35;
  const std::vector<bool> rigidA = {true, true, true, false, false, false};
  const Push strict = push(posed, rigidA);
  EXPECT_EQ(strict.rounds, 0);
  EXPECT_EQ(strict.p, posed);
  CorrectionParams loose;
  loose.crossingPushStretch = 1.0;
  const Push r = push(posed, rigidA, loose);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_NEAR(r.p[3].z, loose.contactGap, 1e-12);
}

TEST(CrossingPush, RefusesArraysOfTheWrongSize) {
  IntersectionGuard guard(twoSheets());
  std::vector<glm::dvec3> p = restSkin();
  std::vector<bool> guarded(6), pushed(5);
  EXPECT_THROW(pushCrossingsApart(restSkin(), binding(std::vector<bool>(6, false)), {}, p, kNoLimit,
                                  guard, std::vector<bool>(6, false), p, guarded, pushed),
               std::invalid_argument);
}

}  // namespace
}  // namespace isoskin
