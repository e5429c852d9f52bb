#include "isoskin/implicit/fold_relaxation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>

#include "isoskin/rig/weld.h"

namespace isoskin {
namespace {

constexpr int kSide = 11;         // vertices along each side of a sheet
constexpr double kStretch = 1e9;  // no spike limit (correction.max_stretch)

// `sheets` square sheets of kSide x kSide vertices (spacing 1), each a shallow bowl
// z = 0.04 (x^2 + y^2) around its middle (so the one-rings carry detail), sheet k offset by
// `offset` * k; one joint moves them all.
Rig sheetsRig(int sheets, const glm::vec3& offset) {
  Rig rig;
  rig.name = "sheets";
  rig.nodes.push_back({"root", -1, {}});
  rig.joints.push_back({"root", 0, -1, glm::mat4(1.0f)});
  const int h = kSide / 2;
  for (int k = 0; k < sheets; ++k) {
    const uint32_t first = static_cast<uint32_t>(rig.restPositions.size());
    for (int j = 0; j < kSide; ++j)
      for (int i = 0; i < kSide; ++i) {
        const float x = float(i - h), y = float(j - h);
        rig.restPositions.push_back(glm::vec3(x, y, 0.04f * (x * x + y * y)) + float(k) * offset);
      }
    for (int j = 0; j + 1 < kSide; ++j)
      for (int i = 0; i + 1 < kSide; ++i) {
        const uint32_t a = first + uint32_t(j * kSide + i), b = a + 1, c = a + kSide, d = c + 1;
        rig.triangles.push_back({a, b, d});
        rig.triangles.push_back({a, d, c});
      }
  }
  for (size_t v = 0; v < rig.restPositions.size(); ++v) {
    rig.weights.joints.push_back(0);
    rig.weights.weights.push_back(1.0f);
    rig.weights.offsets.push_back(static_cast<uint32_t>(v + 1));
  }
  rig.meshes.push_back({"sheets", 0, static_cast<uint32_t>(rig.restPositions.size()), 0,
                        static_cast<uint32_t>(rig.triangles.size())});
  rig.welding = weldByPosition(rig.restPositions, 0.0f);
  return rig;
}

uint32_t middle() {
  return uint32_t((kSide / 2) * (kSide + 1));
}

// Folds the sheet: the middle column's five middle vertices go `shift` along x and 0.1 up (in
// the frame `s`), so the strip lies under the sheet there and the triangles joining it to the
// column before it pass through the sheet.
void foldStrip(const glm::mat4& s, float shift, std::vector<glm::dvec3>& p) {
  for (int j = kSide / 2 - 2; j <= kSide / 2 + 2; ++j)
    p[size_t(j * kSide + kSide / 2)] += glm::dvec3(glm::mat3(s) * glm::vec3(shift, 0.0f, 0.1f));
}

std::vector<glm::dvec3> posed(const Rig& rig, const glm::mat4& m) {
  std::vector<glm::dvec3> p;
  for (const glm::vec3& q : rig.restPositions)
    p.push_back(glm::dvec3(m * glm::vec4(q, 1.0f)));
  return p;
}

size_t crossingPairs(const RestMesh& mesh, const std::vector<glm::dvec3>& p) {
  std::vector<glm::vec3> f(p.begin(), p.end());
  return intersectingTrianglePairs(f, mesh.triangles, mesh.triangles).size();
}

// Six times the signed volume under the triangles (divergence theorem): between two skins that
// share their border, the difference is the volume between them.
double sixVolume(const RestMesh& mesh, const std::vector<glm::dvec3>& p) {
  double six = 0.0;
  for (const glm::uvec3& c : mesh.triangles)
    six += glm::dot(p[c.x], glm::cross(p[c.y], p[c.z]));
  return six;
}

struct Relaxed {
  size_t folds = 0;
  std::vector<glm::dvec3> positions;
  std::vector<bool> moved;
};

Relaxed relax(const Rig& rig, const glm::mat4& skinning, std::vector<glm::dvec3> p,
              int rounds = 5) {
  FoldRelaxation fold(rig, *restMeshOf(rig));
  Relaxed r;
  r.moved.assign(p.size(), false);
  r.folds = fold.apply({skinning}, 4, 0, 1, rounds, kStretch, p, r.moved);
  r.positions = std::move(p);
  return r;
}

TEST(FoldRelaxation, SmoothsAFoldApartTowardTheRestShapeAndLeavesTheRestAlone) {
  const Rig rig = sheetsRig(1, glm::vec3(0.0f));
  const std::shared_ptr<const RestMesh> keep = restMeshOf(rig);
  const RestMesh& mesh = *keep;
  // A rigid pose, so the rest one-rings must be carried by the transform.
  const glm::mat4 s = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(3, -2, 1)), 1.2f,
                                  glm::normalize(glm::vec3(1, 2, 3)));
  const std::vector<glm::dvec3> expected = posed(rig, s);
  std::vector<glm::dvec3> p = expected;
  const uint32_t v = middle();
  foldStrip(s, 2.5f, p);
  ASSERT_EQ(crossingPairs(mesh, expected), 0u);
  const size_t before = crossingPairs(mesh, p);
  ASSERT_GT(before, 0u);

  const Relaxed r = relax(rig, s, p);
  EXPECT_EQ(r.folds, before);
  EXPECT_EQ(crossingPairs(mesh, r.positions), 0u);
  // Toward where the rest shape says, as far as the fold needed to come apart.
  EXPECT_LT(glm::distance(r.positions[v], expected[v]), 0.6 * glm::distance(p[v], expected[v]));
  EXPECT_TRUE(r.moved[v]);
  // Only the fold's neighbourhood moved: the strip, its fold triangles and two rings around them.
  for (size_t w = 0; w < p.size(); ++w) {
    const int i = int(w % kSide) - kSide / 2, j = int(w / kSide) - kSide / 2;
    if (!r.moved[w]) {
      EXPECT_EQ(r.positions[w], p[w]) << w;
    } else {
      EXPECT_TRUE(std::abs(i) <= 3 && std::abs(j) <= 4) << w;
    }
  }
  EXPECT_FALSE(r.moved[0]);
  EXPECT_FALSE(r.moved[kSide * kSide - 1]);
  // The volume the smoothing took is given back: none lies between the skin before and after.
  const double scale = sixVolume(mesh, p) - sixVolume(mesh, expected);
  ASSERT_GT(std::abs(scale), 1e-3);
  EXPECT_NEAR(sixVolume(mesh, r.positions), sixVolume(mesh, p), 1e-6 * std::abs(scale));
}

TEST(FoldRelaxation, ASkinWithoutFoldsDoesNotMove) {
  const Rig rig = sheetsRig(1, glm::vec3(0.0f));
  const glm::mat4 s = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1));
  const std::vector<glm::dvec3> p = posed(rig, s);
  const Relaxed r = relax(rig, s, p);
  EXPECT_EQ(r.folds, 0u);
  EXPECT_EQ(r.positions, p);
  EXPECT_EQ(r.moved, std::vector<bool>(p.size(), false));
}

TEST(FoldRelaxation, AFoldThatDoesNotComeApartIsLeftAsItWas) {
  const Rig rig = sheetsRig(1, glm::vec3(0.0f));
  std::vector<glm::dvec3> p = posed(rig, glm::mat4(1.0f));
  // Far across the sheet: one round of one smoothing step cannot take it out.
  foldStrip(glm::mat4(1.0f), 4.5f, p);
  ASSERT_GT(crossingPairs(*restMeshOf(rig), p), 0u);
  const Relaxed r = relax(rig, glm::mat4(1.0f), p, 1);
  EXPECT_GT(r.folds, 0u);
  EXPECT_EQ(r.positions, p);
  EXPECT_EQ(r.moved, std::vector<bool>(p.size(), false));
}

TEST(FoldRelaxation, SkinCrossingAnotherPieceIsNotAFold) {
  // Two sheets, the second 0.5 above the first and tilted through it in the pose: they cross,
  // but no smoothing of either piece of skin can take one out of the other.
  const Rig rig = sheetsRig(2, glm::vec3(0, 0, 0.5f));
  std::vector<glm::dvec3> p = posed(rig, glm::mat4(1.0f));
  for (size_t w = kSide * kSide; w < p.size(); ++w)
    p[w].z -= 0.1 * (p[w].x + kSide / 2);
  ASSERT_GT(crossingPairs(*restMeshOf(rig), p), 0u);
  const Relaxed r = relax(rig, glm::mat4(1.0f), p);
  EXPECT_EQ(r.folds, 0u);
  EXPECT_EQ(r.positions, p);
  EXPECT_EQ(r.moved, std::vector<bool>(p.size(), false));
}

TEST(FoldRelaxation, TheSmoothingCrossesNothingThatDidNotCrossBefore) {
  // A second piece of skin lies where the folded strip comes back to: a narrow patch just
  // above the bowl's middle, under the fold (far away at rest). Smoothing the fold apart all
  // the way would push the sheet through it.
  const Rig rig = sheetsRig(2, glm::vec3(0, 0, 5.0f));
  const std::shared_ptr<const RestMesh> keep = restMeshOf(rig);
  std::vector<glm::dvec3> p = posed(rig, glm::mat4(1.0f));
  foldStrip(glm::mat4(1.0f), 2.5f, p);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const double y = j - kSide / 2;
      p[size_t(kSide * kSide + j * kSide + i)] =
          glm::dvec3(0.16 * (i - kSide / 2), y, 0.04 * y * y + 0.01);
    }
  std::vector<glm::vec3> f(p.begin(), p.end());
  const std::vector<TrianglePair> before =
      intersectingTrianglePairs(f, keep->triangles, keep->triangles);
  ASSERT_GT(before.size(), 0u);
  const Relaxed r = relax(rig, glm::mat4(1.0f), p);
  EXPECT_GT(r.folds, 0u);
  f.assign(r.positions.begin(), r.positions.end());
  for (const TrianglePair& q : intersectingTrianglePairs(f, keep->triangles, keep->triangles))
    EXPECT_TRUE(std::binary_search(before.begin(), before.end(), q))
        << q.first << " " << q.second << " cross only after";
}

TEST(FoldRelaxation, OneRelaxationGivesTheSameSkinEveryTimeItIsAsked) {
  const Rig rig = sheetsRig(1, glm::vec3(0.0f));
  const glm::mat4 s = glm::scale(glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0)),
                                 glm::vec3(1.5f, 1.0f, 0.8f));  // not rigid
  std::vector<glm::dvec3> folded = posed(rig, s), clean = folded;
  foldStrip(s, 2.5f, folded);
  FoldRelaxation fold(rig, *restMeshOf(rig));
  auto once = [&](std::vector<glm::dvec3> p) {
    std::vector<bool> moved(p.size(), false);
    fold.apply({s}, 4, 0, 1, 5, kStretch, p, moved);
    return p;
  };
  const std::vector<glm::dvec3> first = once(folded);
  EXPECT_NE(first, folded);
  EXPECT_EQ(once(clean), clean);
  EXPECT_EQ(once(folded), first);
  EXPECT_EQ(relax(rig, s, folded).positions, first);
}

TEST(FoldRelaxation, AFoldSmoothedApartOnlyByStretchingAnEdgePastTheLimitIsLeftAsItWas) {
  const Rig rig = sheetsRig(1, glm::vec3(0.0f));
  const glm::mat4 s(1.0f);
  std::vector<glm::dvec3> p = posed(rig, s);
  foldStrip(s, 2.5f, p);
  FoldRelaxation fold(rig, *restMeshOf(rig));
  std::vector<glm::dvec3> q = p;
  std::vector<bool> moved(p.size(), false);
  EXPECT_GT(fold.apply({s}, 4, 0, 1, 5, 1e-3, q, moved), 0u);
  EXPECT_EQ(q, p);
  EXPECT_EQ(moved, std::vector<bool>(p.size(), false));
  EXPECT_NE(relax(rig, s, p).positions, p);  // it comes apart without the limit
}

TEST(FoldRelaxation, RefusesArraysOfTheWrongSize) {
  const Rig rig = sheetsRig(1, glm::vec3(0.0f));
  FoldRelaxation fold(rig, *restMeshOf(rig));
  std::vector<glm::dvec3> p = posed(rig, glm::mat4(1.0f));
  std::vector<bool> moved(p.size() - 1);
  EXPECT_THROW(fold.apply({glm::mat4(1.0f)}, 4, 0, 1, 5, kStretch, p, moved),
               std::invalid_argument);
  moved.resize(p.size());
  EXPECT_THROW(fold.apply({}, 4, 0, 1, 5, kStretch, p, moved), std::invalid_argument);
  std::vector<glm::dvec3> shorter(p.begin(), p.end() - 1);
  EXPECT_THROW(fold.apply({glm::mat4(1.0f)}, 4, 0, 1, 5, kStretch, shorter, moved),
               std::invalid_argument);
}

}  // namespace
}  // namespace isoskin
