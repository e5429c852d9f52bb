#include "isoskin/quality/quality_metrics.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/weld.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A rig with only geometry (the metrics need no skeleton), welded by position.
Rig meshRig(std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles) {
  Rig rig;
  rig.restPositions = std::move(positions);
  rig.triangles = std::move(triangles);
  rig.welding = weldByPosition(rig.restPositions, 1e-6f * rig.boundingDiagonal());
  return rig;
}

/// The unit cube [0, 1]^3, 8 vertices, 12 triangles wound counter-clockwise from outside.
Rig unitCube() {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 8; ++i)
    p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Faces as quads (a, b, c, d) counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<glm::uvec3> t;
  for (const auto& q : quads) {
    t.emplace_back(q[0], q[1], q[2]);
    t.emplace_back(q[0], q[2], q[3]);
  }
  return meshRig(p, t);
}

/// The cube with 4 vertices of its own per face (24), as files split vertices for UV seams.
Rig seamCube() {
  const Rig cube = unitCube();
  std::vector<glm::vec3> p;
  std::vector<glm::uvec3> t;
  for (size_t f = 0; f < 6; ++f) {
    const glm::uvec3 t0 = cube.triangles[2 * f], t1 = cube.triangles[2 * f + 1];
    const uint32_t quad[4] = {t0.x, t0.y, t0.z, t1.z};
    const uint32_t base = static_cast<uint32_t>(p.size());
    for (uint32_t k : quad)
      p.push_back(cube.restPositions[k]);
    t.emplace_back(base, base + 1, base + 2);
    t.emplace_back(base, base + 2, base + 3);
  }
  return meshRig(p, t);
}

std::vector<glm::vec3> transformed(const std::vector<glm::vec3>& p, const glm::mat4& m) {
  std::vector<glm::vec3> out;
  for (const glm::vec3& v : p)
    out.emplace_back(m * glm::vec4(v, 1.0f));
  return out;
}

TEST(QualityMetrics, SignedVolumeOfCubeAndTetrahedron) {
  const Rig cube = unitCube();
  EXPECT_NEAR(signedVolume(cube.restPositions, cube.triangles), 1.0, 1e-12);
  // Independent of where the mesh is (the divergence theorem on a closed surface).
  const glm::mat4 far = glm::translate(glm::mat4(1.0f), glm::vec3(100, -50, 7));
  EXPECT_NEAR(signedVolume(transformed(cube.restPositions, far), cube.triangles), 1.0, 1e-9);
  // Reversed winding: negative.
  std::vector<glm::uvec3> inward;
  for (const glm::uvec3& t : cube.triangles)
    inward.emplace_back(t.x, t.z, t.y);
  EXPECT_NEAR(signedVolume(cube.restPositions, inward), -1.0, 1e-12);
  // The unit right tetrahedron: 1/6.
  const std::vector<glm::vec3> tp = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<glm::uvec3> tt = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_NEAR(signedVolume(tp, tt), 1.0 / 6.0, 1e-12);
  EXPECT_EQ(signedVolume(tp, {}), 0.0);
}

TEST(QualityMetrics, CubeRestDataAndScaling) {
  const Rig cube = unitCube();
  const QualityRest rest = makeQualityRest(cube);
  EXPECT_EQ(rest.componentCount(), 1u);
  EXPECT_EQ(rest.closedComponentCount(), 1u);
  EXPECT_EQ(rest.edges.size(), 18u);  // 12 cube edges + 6 face diagonals
  EXPECT_NEAR(rest.restClosedVolume, 1.0, 1e-12);
  EXPECT_TRUE(rest.restIntersections.empty());

  const QualityMetrics same = measureQuality(rest, cube.restPositions, cube.restPositions);
  ASSERT_TRUE(same.volumeRatio.has_value());
  EXPECT_NEAR(*same.volumeRatio, 1.0, 1e-12);
  EXPECT_EQ(same.selfIntersections, 0u);
  EXPECT_EQ(same.meanEdgeDistortion, 0.0);
  EXPECT_EQ(same.maxEdgeDistortion, 0.0);
  ASSERT_TRUE(same.displacement.has_value());
  EXPECT_EQ(same.displacement->max, 0.0);

  // Scaled by 2 about its centre: volume x8, every edge twice as long.
  const glm::mat4 scale =
      glm::translate(glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)), glm::vec3(-0.5f));
  const std::vector<glm::vec3> big = transformed(cube.restPositions, scale);
  const QualityMetrics m = measureQuality(rest, big);
  EXPECT_NEAR(*m.volumeRatio, 8.0, 1e-9);
  EXPECT_NEAR(m.closedVolume, 8.0, 1e-9);
  EXPECT_NEAR(m.meanEdgeDistortion, 1.0, 1e-6);
  EXPECT_NEAR(m.maxEdgeDistortion, 1.0, 1e-6);
  EXPECT_FALSE(m.displacement.has_value());

  // One vertex pushed down through the bottom face: new intersections appear.
  std::vector<glm::vec3> dented = cube.restPositions;
  dented[7] = glm::vec3(0.5f, 0.5f, -0.5f);
  EXPECT_GT(measureQuality(rest, dented).selfIntersections, 0u);
}

TEST(QualityMetrics, DisplacementFromReference) {
  const Rig cube = unitCube();
  const QualityRest rest = makeQualityRest(cube);
  const std::vector<glm::vec3> moved =
      transformed(cube.restPositions, glm::translate(glm::mat4(1.0f), glm::vec3(3, 4, 0)));
  const QualityMetrics m = measureQuality(rest, moved, cube.restPositions);
  ASSERT_TRUE(m.displacement.has_value());
  EXPECT_NEAR(m.displacement->max, 5.0, 1e-6);
  EXPECT_NEAR(m.displacement->mean, 5.0, 1e-6);
  EXPECT_NEAR(m.displacement->maxRelative, 5.0 / std::sqrt(3.0), 1e-6);
  EXPECT_NEAR(m.displacement->meanRelative, 5.0 / std::sqrt(3.0), 1e-6);
  // Rigid motion changes neither volume nor edges.
  EXPECT_NEAR(*m.volumeRatio, 1.0, 1e-9);
  EXPECT_LT(m.maxEdgeDistortion, 1e-6);
  EXPECT_THROW(measureQuality(rest, {glm::vec3(0.0f)}), std::invalid_argument);
  EXPECT_THROW(measureQuality(rest, moved, {glm::vec3(0.0f)}), std::invalid_argument);
}

TEST(QualityMetrics, JitterIsTheSecondDifferenceOverTheDiagonal) {
  const Rig cube = unitCube();
  const QualityRest rest = makeQualityRest(cube);
  auto moved = [&](const glm::vec3& by) {
    return transformed(cube.restPositions, glm::translate(glm::mat4(1.0f), by));
  };
  // Steady motion, turning or not, has none beyond its acceleration.
  EXPECT_NEAR(frameJitter(rest, moved({0, 0, 0}), moved({0.5f, 0, 0}), moved({1, 0, 0})), 0.0,
              1e-6);
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(10.0f), glm::vec3(0, 0, 1));
  const std::vector<glm::vec3> turned = transformed(cube.restPositions, turn);
  const std::vector<glm::vec3> twice = transformed(turned, turn);
  // |x2 - 2 x1 + x0| of a point at r from the axis turned by 10 degrees twice: 4 r sin^2(5 deg).
  const double corner = std::sqrt(2.0), sin5 = std::sin(glm::radians(5.0));
  EXPECT_NEAR(frameJitter(rest, cube.restPositions, turned, twice),
              4.0 * corner * sin5 * sin5 / std::sqrt(3.0), 1e-6);
  // One vertex alternating by 0.1 while the rest hold: 4 times its half-distance, 0.2.
  std::vector<glm::vec3> flicker = cube.restPositions;
  flicker[3].z += 0.1f;
  EXPECT_NEAR(frameJitter(rest, cube.restPositions, flicker, cube.restPositions),
              0.2 / std::sqrt(3.0), 1e-6);
  EXPECT_THROW(frameJitter(rest, cube.restPositions, flicker, {}), std::invalid_argument);
}

TEST(QualityMetrics, SeamsWeldIntoOneClosedComponent) {
  const Rig seams = seamCube();
  ASSERT_EQ(seams.vertexCount(), 24u);
  ASSERT_EQ(seams.welding.weldedCount, 8u);
  const QualityRest rest = makeQualityRest(seams);
  EXPECT_EQ(rest.componentCount(), 1u);
  EXPECT_EQ(rest.closedComponentCount(), 1u);
  EXPECT_EQ(rest.edges.size(), 18u);
  EXPECT_NEAR(rest.restClosedVolume, 1.0, 1e-12);

  // Without welding the faces are six open pieces: no volume to speak of.
  Rig unwelded = seams;
  unwelded.welding = weldByPosition(unwelded.restPositions, 0.0f);
  unwelded.welding.toWelded.clear();
  for (uint32_t v = 0; v < 24; ++v)
    unwelded.welding.toWelded.push_back(v);
  unwelded.welding.weldedCount = 24;
  const QualityRest apart = makeQualityRest(unwelded);
  EXPECT_EQ(apart.componentCount(), 6u);
  EXPECT_EQ(apart.closedComponentCount(), 0u);
  EXPECT_FALSE(measureQuality(apart, unwelded.restPositions).volumeRatio.has_value());
}

TEST(QualityMetrics, OpenComponentsHaveNoVolume) {
  Rig open = unitCube();
  open.triangles.resize(10);  // drop the last face
  const QualityRest rest = makeQualityRest(open);
  EXPECT_EQ(rest.closedComponentCount(), 0u);
  EXPECT_FALSE(measureQuality(rest, open.restPositions).volumeRatio.has_value());

  // A closed cube next to an open square: only the cube counts.
  Rig both = unitCube();
  const uint32_t base = static_cast<uint32_t>(both.restPositions.size());
  for (const glm::vec3& p :
       {glm::vec3(5, 0, 0), glm::vec3(6, 0, 0), glm::vec3(6, 1, 0), glm::vec3(5, 1, 0)})
    both.restPositions.push_back(p);
  both.triangles.emplace_back(base, base + 1, base + 2);
  both.triangles.emplace_back(base, base + 2, base + 3);
  both.welding = weldByPosition(both.restPositions, 1e-6f);
  const QualityRest mixed = makeQualityRest(both);
  EXPECT_EQ(mixed.componentCount(), 2u);
  EXPECT_EQ(mixed.closedComponentCount(), 1u);
  std::vector<glm::vec3> posed = both.restPositions;
  for (uint32_t v = base; v < base + 4; ++v)
    posed[v] *= 3.0f;  // the square moves freely
  EXPECT_NEAR(*measureQuality(mixed, posed).volumeRatio, 1.0, 1e-12);

  // Inconsistent winding (one face flipped) is not a closed, oriented surface.
  Rig flipped = unitCube();
  std::swap(flipped.triangles[0].y, flipped.triangles[0].z);
  std::swap(flipped.triangles[1].y, flipped.triangles[1].z);
  EXPECT_EQ(makeQualityRest(flipped).closedComponentCount(), 0u);
}

TEST(QualityMetrics, SummaryOverFrames) {
  std::vector<QualityMetrics> frames(3);
  frames[0].volumeRatio = 1.0;
  frames[1].volumeRatio = 0.9;
  frames[2].volumeRatio = 1.05;
  frames[0].selfIntersections = 0;
  frames[1].selfIntersections = 10;
  frames[2].selfIntersections = 5;
  frames[0].meanEdgeDistortion = 0.0;
  frames[1].meanEdgeDistortion = 0.3;
  frames[2].meanEdgeDistortion = 0.6;
  frames[1].maxEdgeDistortion = 0.9;
  frames[2].displacement = DisplacementStats{2.0, 1.0, 0.2, 0.1};
  frames[1].displacement = DisplacementStats{4.0, 0.5, 0.4, 0.05};
  const QualitySummary s = summariseQuality(frames);
  EXPECT_EQ(s.frames, 3u);
  EXPECT_NEAR(*s.meanVolumeRatio, 2.95 / 3.0, 1e-12);
  EXPECT_NEAR(*s.worstVolumeRatio, 0.9, 1e-12);        // farthest from 1
  EXPECT_NEAR(*s.meanVolumeError, 0.15 / 3.0, 1e-12);  // the gain does not cancel the loss
  EXPECT_NEAR(s.meanSelfIntersections, 5.0, 1e-12);
  EXPECT_EQ(s.maxSelfIntersections, 10u);
  EXPECT_NEAR(s.meanEdgeDistortion, 0.3, 1e-12);
  EXPECT_NEAR(s.maxEdgeDistortion, 0.9, 1e-12);
  ASSERT_TRUE(s.displacement.has_value());
  EXPECT_NEAR(s.displacement->max, 4.0, 1e-12);
  EXPECT_NEAR(s.displacement->mean, 0.75, 1e-12);
  EXPECT_NEAR(s.displacement->maxRelative, 0.4, 1e-12);
  EXPECT_NEAR(s.displacement->meanRelative, 0.075, 1e-12);

  EXPECT_FALSE(s.maxJitter.has_value());  // no frame had one
  frames[1].jitter = 0.02;
  frames[2].jitter = 0.04;
  EXPECT_NEAR(*summariseQuality(frames).maxJitter, 0.04, 1e-12);
  EXPECT_NEAR(*summariseQuality(frames).meanJitter, 0.03, 1e-12);  // over the frames with one

  std::vector<QualityMetrics> open(2);
  EXPECT_FALSE(summariseQuality(open).meanVolumeRatio.has_value());
  EXPECT_FALSE(summariseQuality(open).meanVolumeError.has_value());
  EXPECT_FALSE(summariseQuality(open).displacement.has_value());
  EXPECT_EQ(summariseQuality({}).frames, 0u);
}

// --- The default arm (DESIGN.md, "Test data") ---

TEST(QualityMetrics, ArmRestVolumeIsThePrism) {
  const Rig arm = makeArmRig();
  const QualityRest rest = makeQualityRest(arm);
  EXPECT_EQ(rest.componentCount(), 1u);
  EXPECT_EQ(rest.closedComponentCount(), 1u);
  EXPECT_EQ(rest.edges.size(), 3u * 2594u - 6u);  // Euler: E = V + F - 2, F = 2V - 4
  // The 32-gon prism: pi r^2 L times the polygon's area factor 32 / (2 pi) sin(2 pi / 32).
  const double factor = 32.0 / (2.0 * kPi) * std::sin(2.0 * kPi / 32.0);
  const double analytic = kPi * 1.0 * 1.0 * 10.0 * factor;
  std::printf("arm rest volume %.6f, analytic %.6f (factor %.6f)\n", rest.restClosedVolume,
              analytic, factor);
  EXPECT_NEAR(rest.restClosedVolume, analytic, 1e-5 * analytic);
  EXPECT_TRUE(rest.restIntersections.empty());

  const QualityMetrics m = measureQuality(rest, arm.restPositions, arm.restPositions);
  EXPECT_NEAR(*m.volumeRatio, 1.0, 1e-12);
  EXPECT_EQ(m.selfIntersections, 0u);
  EXPECT_EQ(m.maxEdgeDistortion, 0.0);
}

/// The arm with the elbow at `degrees` about x, deformed by `method`, measured against LBS.
QualityMetrics armBent(const Rig& arm, const QualityRest& rest, const std::string& method,
                       float degrees) {
  Pose pose = restPose(arm);
  applyRotations(arm, {{1, glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0))}}, pose);
  std::vector<glm::vec3> posed, lbs;
  makeBaseDeformer(arm, method)->deform(pose, posed);
  makeBaseDeformer(arm, "lbs")->deform(pose, lbs);
  const QualityMetrics m = measureQuality(rest, posed, lbs);
  std::printf(
      "arm %3.0f deg %-9s volume %7.3f%%  new self-intersecting pairs %4zu  "
      "edge distortion mean %.4f max %.4f  from LBS max %.4f mean %.4f\n",
      degrees, method.c_str(), 100.0 * *m.volumeRatio, m.selfIntersections, m.meanEdgeDistortion,
      m.maxEdgeDistortion, m.displacement->max, m.displacement->mean);
  return m;
}

TEST(QualityMetrics, ArmBendFigures) {
  const Rig arm = makeArmRig();
  const QualityRest rest = makeQualityRest(arm);
  for (float degrees : {90.0f, 120.0f})
    for (const char* method : {"lbs", "dqs", "deltamush"})
      armBent(arm, rest, method, degrees);
}

}  // namespace
}  // namespace isoskin
