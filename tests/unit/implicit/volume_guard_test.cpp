#include "isoskin/implicit/volume_guard.h"

#include <gtest/gtest.h>

namespace isoskin {
namespace {

// A unit octahedron (closed, outward wound, volume 4/3: vertices 0..5) and one open triangle
// (vertices 6..8) beside it.
RestMesh octahedronAndTriangle() {
  RestMesh m;
  m.positions = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
                 {0, 0, -1}, {3, 0, 0},  {4, 0, 0}, {3, 1, 0}};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5},
                 {1, 2, 5}, {3, 1, 5}, {0, 3, 5}, {6, 7, 8}};
  m.triangleComponent = {0, 0, 0, 0, 0, 0, 0, 0, 1};
  m.componentClosed = {true, false};
  // One-rings: every other octahedron vertex but the opposite one; the triangle's corners.
  for (uint32_t v = 0; v < 9; ++v) {
    for (uint32_t u = 0; u < 9; ++u) {
      const bool octahedron = v < 6 && u < 6 && u != v && u / 2 != v / 2;
      const bool triangle = v >= 6 && u >= 6 && u != v;
      if (octahedron || triangle) m.neighbours.ids.push_back(u);
    }
    m.neighbours.offsets.push_back(static_cast<uint32_t>(m.neighbours.ids.size()));
  }
  return m;
}

double octahedronVolume(const std::vector<glm::dvec3>& p) {
  const RestMesh m = octahedronAndTriangle();
  double six = 0.0;
  for (size_t t = 0; t < 8; ++t)
    six += glm::dot(p[m.triangles[t].x], glm::cross(p[m.triangles[t].y], p[m.triangles[t].z]));
  return six / 6.0;
}

std::vector<glm::dvec3> scaled(const RestMesh& m, double s) {
  std::vector<glm::dvec3> p;
  for (const glm::vec3& q : m.positions)
    p.push_back(glm::dvec3(q) * s);
  return p;
}

TEST(VolumeGuard, GivesBackWhatASmoothingTookOverTheSmoothedSkin) {
  // The smoothing took both poles 0.2 in (volume 4 h / 3 for poles at +-h). Not spread: they go
  // out along their normals by the mean of what they moved, and the equator, which did not move,
  // stays.
  const RestMesh m = octahedronAndTriangle();
  const VolumeGuard guard(m);
  const std::vector<glm::dvec3> before = scaled(m, 1.0);
  std::vector<glm::dvec3> p = before;
  p[4].z = 0.8;
  p[5].z = -0.8;
  p[7].x += 0.3;  // the open triangle has no volume to keep
  const std::vector<glm::dvec3> smoothed = p;
  guard.keep(before, before, std::vector<bool>(9, false), 0, p);
  EXPECT_NEAR(octahedronVolume(p), 4.0 / 3.0, 1e-9);
  EXPECT_NEAR(glm::length(p[4] - glm::dvec3(0, 0, 1)), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(p[5] - glm::dvec3(0, 0, -1)), 0.0, 1e-9);
  for (size_t v : {0, 1, 2, 3, 6, 7, 8})
    EXPECT_EQ(p[v], smoothed[v]) << v;

  // A held pole stays; the other goes out by at most what it moved (t = 1), short of the volume.
  p = smoothed;
  std::vector<bool> held(9, false);
  held[5] = true;
  guard.keep(before, before, held, 0, p);
  EXPECT_NEAR(p[4].z, 1.0, 1e-9);
  EXPECT_EQ(p[5], smoothed[5]);
  EXPECT_NEAR(octahedronVolume(p), 2.0 / 3.0 * 1.8, 1e-9);

  // Spread one ring: the equator, next to both poles, goes out by half as much as they do, along
  // the base's normals (radially), and the volume comes back with less of it.
  p = smoothed;
  guard.keep(before, before, std::vector<bool>(9, false), 1, p);
  EXPECT_NEAR(octahedronVolume(p), 4.0 / 3.0, 1e-9);
  const double pole = p[4].z - smoothed[4].z;
  EXPECT_GT(pole, 0.0);
  EXPECT_LT(pole, 0.2);
  for (size_t v : {0, 1, 2, 3}) {
    EXPECT_NEAR(glm::length(p[v]) - 1.0, 0.5 * pole, 1e-9) << v;
    EXPECT_NEAR(glm::length(glm::cross(p[v], before[v])), 0.0, 1e-12) << v;
  }

  // Nothing lost, nothing moves.
  p = before;
  guard.keep(before, before, std::vector<bool>(9, false), 1, p);
  EXPECT_EQ(p, before);
}

TEST(VolumeGuard, GivesBackTheVolumeTheCorrectionTookAndNoMore) {
  const RestMesh m = octahedronAndTriangle();
  const VolumeGuard guard(m);
  const std::vector<glm::dvec3> base = scaled(m, 1.1);  // the base bulged
  std::vector<glm::dvec3> p = scaled(m, 0.9);           // the correction shrank it
  p[6] += glm::dvec3(0, 0, -0.5);                       // the open triangle has no volume
  const std::vector<glm::dvec3> before = p;
  guard.apply(base, std::vector<bool>(9, false), p);
  EXPECT_NEAR(octahedronVolume(p), 4.0 / 3.0, 1e-9);
  for (size_t v = 0; v < 6; ++v) {  // back along the normal to the rest radius, not beyond
    EXPECT_NEAR(glm::length(p[v]), 1.0, 1e-9) << v;
    EXPECT_NEAR(glm::length(glm::cross(p[v], before[v])), 0.0, 1e-12) << v;
  }
  EXPECT_EQ(p[6], before[6]);
}

TEST(VolumeGuard, UndoesAtMostTheInwardPartAndHoldsContacts) {
  const RestMesh m = octahedronAndTriangle();
  const VolumeGuard guard(m);
  const std::vector<glm::dvec3> base = scaled(m, 0.95);  // the base lost volume already
  std::vector<glm::dvec3> p = scaled(m, 0.8);
  p[2] += glm::dvec3(0.1, 0, 0);  // a tangential part stays
  std::vector<bool> held(9, false);
  held[4] = true;
  guard.apply(base, held, p);
  EXPECT_EQ(p[4], glm::dvec3(0, 0, 0.8));  // a contact vertex stays on its side
  for (size_t v : {0, 1, 3, 5})
    EXPECT_NEAR(glm::length(p[v]), 0.95, 1e-9) << v;
  EXPECT_NEAR(p[2].y, 0.95, 1e-9);  // the normal of the base skin at vertex 2 is +y
  EXPECT_NEAR(p[2].x, 0.1, 1e-9);
  EXPECT_LT(octahedronVolume(p), 4.0 / 3.0);
}

TEST(VolumeGuard, SkinPressedFlatAtAContactComesOutAroundIt) {
  const RestMesh m = octahedronAndTriangle();
  const VolumeGuard guard(m);
  const std::vector<glm::dvec3> base = scaled(m, 1.0);
  std::vector<glm::dvec3> p = base;
  p[4] = glm::dvec3(0, 0, 0.7);  // a contact pressed the top in
  std::vector<bool> held(9, false);
  held[4] = true;
  guard.bulge(base, held, 1, p);
  EXPECT_NEAR(octahedronVolume(p), 4.0 / 3.0, 1e-9);  // the base's volume, here the rest's
  EXPECT_EQ(p[4], glm::dvec3(0, 0, 0.7));             // the contact stays
  EXPECT_EQ(p[5], base[5]);                           // two rings away: untouched
  for (size_t v = 0; v < 4; ++v) {  // the first ring comes out along its normal, all alike
    EXPECT_GT(glm::length(p[v]), 1.0) << v;
    EXPECT_NEAR(glm::length(glm::cross(p[v], base[v])), 0.0, 1e-12) << v;
    EXPECT_NEAR(glm::length(p[v]), glm::length(p[0]), 1e-12) << v;
  }
  std::vector<glm::dvec3> flat = base;
  flat[4] = glm::dvec3(0, 0, 0.7);
  guard.bulge(base, held, 0, flat);  // no rings: the contact's loss stays
  EXPECT_NEAR(octahedronVolume(flat), 4.0 / 3.0 - 0.3 * 4.0 / 6.0, 1e-9);
}

TEST(VolumeGuard, LeavesAPieceAtOrAboveItsRestVolumeAlone) {
  const RestMesh m = octahedronAndTriangle();
  const VolumeGuard guard(m);
  const std::vector<glm::dvec3> base = scaled(m, 1.2);
  std::vector<glm::dvec3> p = scaled(m, 1.05);
  const std::vector<glm::dvec3> before = p;
  guard.apply(base, std::vector<bool>(9, false), p);
  EXPECT_EQ(p, before);
}

TEST(VolumeGuard, LeavesAMeshWithoutClosedPiecesAlone) {
  RestMesh m = octahedronAndTriangle();
  m.componentClosed = {false, false};
  const VolumeGuard guard(m);
  const std::vector<glm::dvec3> base = scaled(m, 1.0);
  std::vector<glm::dvec3> p = scaled(m, 0.5);
  std::vector<bool> held(9, false);
  held[4] = true;
  guard.apply(base, held, p);
  guard.bulge(base, held, 2, p);
  EXPECT_EQ(p, scaled(m, 0.5));
}

TEST(VolumeGuard, RefusesArraysOfAnotherSize) {
  const RestMesh m = octahedronAndTriangle();
  const VolumeGuard guard(m);
  std::vector<glm::dvec3> p = scaled(m, 0.5);
  EXPECT_THROW(guard.apply(scaled(m, 1.0), std::vector<bool>(8, false), p), std::invalid_argument);
}

}  // namespace
}  // namespace isoskin
