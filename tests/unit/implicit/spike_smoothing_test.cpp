#include "isoskin/implicit/spike_smoothing.h"

#include <gtest/gtest.h>

#include "isoskin/quality/triangle_bvh.h"
#include "isoskin/rig/weld.h"

namespace isoskin {
namespace {

constexpr int kSide = 7;          // vertices along each side of the sheet, spacing 1, at z = 0
constexpr double kNoLimit = 1e9;  // no spike limit (correction.max_stretch)
constexpr uint32_t kMiddle = (kSide / 2) * (kSide + 1);

// The sheet, and with `obstacle` a small tilted triangle (its own component) that passes
// through the plane z = 0 inside the square to the +x +y of the middle vertex.
Rig sheetRig(bool obstacle) {
  Rig rig;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      rig.restPositions.push_back(glm::vec3(float(i - kSide / 2), float(j - kSide / 2), 0.0f));
  for (int j = 0; j + 1 < kSide; ++j)
    for (int i = 0; i + 1 < kSide; ++i) {
      const uint32_t a = uint32_t(j * kSide + i), b = a + 1, c = a + kSide, d = c + 1;
      rig.triangles.push_back({a, b, d});
      rig.triangles.push_back({a, d, c});
    }
  if (obstacle) {
    const uint32_t first = static_cast<uint32_t>(rig.restPositions.size());
    rig.restPositions.push_back({0.2f, 0.1f, -0.1f});
    rig.restPositions.push_back({0.4f, 0.1f, -0.1f});
    rig.restPositions.push_back({0.3f, 0.3f, 0.1f});
    rig.triangles.push_back({first, first + 1, first + 2});
  }
  rig.welding = weldByPosition(rig.restPositions, 0.0f);
  return rig;
}

struct Smoothed {
  int rounds = 0;
  std::vector<glm::dvec3> p;
  std::vector<bool> guarded, smoothed;
};

// Smooths the spikes of `posed` against the base skinning `base` (both per welded vertex).
Smoothed smooth(const Rig& rig, const std::vector<glm::dvec3>& base,
                const std::vector<glm::dvec3>& posed, const std::vector<bool>& rigid,
                const CorrectionParams& params = {}) {
  const RestMesh mesh = buildRestMesh(rig);
  IntersectionGuard guard(mesh);
  SkinBinding binding;
  binding.rigid = rigid;
  const size_t n = posed.size();
  Smoothed out;
  out.p = posed;
  out.guarded.assign(n, false);
  out.smoothed.assign(n, false);
  out.rounds = smoothSpikes(binding, params, base, kNoLimit, guard, std::vector<bool>(n, false),
                            out.p, out.guarded, out.smoothed);
  return out;
}

std::vector<glm::dvec3> restOf(const Rig& rig) {
  return std::vector<glm::dvec3>(rig.restPositions.begin(), rig.restPositions.end());
}

TEST(SpikeSmoothing, ASpikeTakesItsNeighboursMeanCorrection) {
  // The whole sheet corrected by the same offset, the middle vertex 0.8 further up: its edges
  // stretch by up to 28%, the base's not at all. The middle takes the others' offset, and its
  // six neighbours, whose edges to it were stretched as much, a sixth of its 0.8 each; then
  // every edge is within 1% of its rest length, and a second round finds nothing to smooth.
  const Rig rig = sheetRig(false);
  const std::vector<glm::dvec3> base = restOf(rig);
  const glm::dvec3 offset(0.3, -0.2, 0.1);
  std::vector<glm::dvec3> posed = base;
  for (glm::dvec3& p : posed)
    p += offset;
  posed[kMiddle].z += 0.8;
  const Smoothed r = smooth(rig, base, posed, std::vector<bool>(posed.size(), false));
  EXPECT_EQ(r.rounds, 1);
  const RestMesh mesh = buildRestMesh(rig);
  const VertexRows& ring = mesh.neighbours;
  ASSERT_EQ(ring.size(kMiddle), 6u);
  std::vector<bool> neighbour(posed.size());
  for (uint32_t k = ring.offsets[kMiddle]; k < ring.offsets[kMiddle + 1]; ++k)
    neighbour[ring.ids[k]] = true;
  for (size_t w = 0; w < posed.size(); ++w) {
    const glm::dvec3 expected = w == kMiddle   ? base[w] + offset
                                : neighbour[w] ? posed[w] + glm::dvec3(0.0, 0.0, 0.8 / 6.0)
                                               : posed[w];
    EXPECT_NEAR(glm::length(r.p[w] - expected), 0.0, 1e-12) << w;
    EXPECT_EQ(r.smoothed[w], w == kMiddle || neighbour[w]) << w;
    EXPECT_FALSE(r.guarded[w]) << w;
  }
  const RestEdges edges(mesh);
  EXPECT_GT(edges.worst(posed), 0.25);
  EXPECT_LT(edges.worst(r.p), 0.01);
}

TEST(SpikeSmoothing, LeavesEdgesWithinTheExcessAndRigidSkin) {
  const Rig rig = sheetRig(false);
  const std::vector<glm::dvec3> base = restOf(rig);
  std::vector<glm::dvec3> posed = base;
  posed[kMiddle].z += 0.2;  // its edges 2% longer: within spike_excess (0.05)
  const std::vector<bool> none(posed.size(), false);
  Smoothed r = smooth(rig, base, posed, none);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.p, posed);
  CorrectionParams strict;
  strict.spikeExcess = 0.01;
  r = smooth(rig, base, posed, none, strict);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_EQ(r.p[kMiddle], base[kMiddle]);

  posed[kMiddle].z += 0.6;
  std::vector<bool> rigid = none;
  rigid[kMiddle] = true;
  r = smooth(rig, base, posed, rigid);
  EXPECT_EQ(r.rounds, 0);
  EXPECT_EQ(r.p, posed);
  CorrectionParams off;
  off.spikeRounds = 0;
  EXPECT_EQ(smooth(rig, base, posed, none, off).p, posed);
}

TEST(SpikeSmoothing, NeverAddsACrossing) {
  // The spike's way back to the flat sheet goes through the small triangle that stands across
  // the plane: the guard takes back what would cross it, so the vertex stays above it, lower
  // than it was.
  const Rig rig = sheetRig(true);
  const std::vector<glm::dvec3> base = restOf(rig);
  std::vector<glm::dvec3> posed = base;
  posed[kMiddle].z += 0.8;
  const RestMesh mesh = buildRestMesh(rig);
  auto crossings = [&](const std::vector<glm::dvec3>& p) {
    const std::vector<glm::vec3> f(p.begin(), p.end());
    return intersectingTrianglePairs(f, mesh.triangles, mesh.triangles).size();
  };
  ASSERT_EQ(crossings(posed), 0u);
  const Smoothed r = smooth(rig, base, posed, std::vector<bool>(posed.size(), false));
  EXPECT_GE(r.rounds, 1);
  EXPECT_EQ(crossings(r.p), 0u);
  EXPECT_TRUE(r.guarded[kMiddle]);
  EXPECT_GT(r.p[kMiddle].z, base[kMiddle].z);
  EXPECT_LT(r.p[kMiddle].z, posed[kMiddle].z);
}

}  // namespace
}  // namespace isoskin
