#include "isoskin/quality/quality_metrics.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "isoskin/rig/rest_mesh.h"

namespace isoskin {
namespace {

/// Per component, the signed volume of its triangles over `positions`, each about the first
/// vertex of the component's first triangle (the divergence theorem holds for any origin on a
/// closed surface; a nearby one keeps the sum well conditioned).
std::vector<double> componentVolumes(const QualityRest& rest,
                                     const std::vector<glm::vec3>& positions) {
  std::vector<double> volume(rest.componentCount(), 0.0);
  std::vector<glm::dvec3> origin(rest.componentCount());
  std::vector<bool> seen(rest.componentCount(), false);
  for (size_t t = 0; t < rest.triangles.size(); ++t) {
    const uint32_t c = rest.triangleComponent[t];
    const glm::uvec3& tri = rest.triangles[t];
    if (!seen[c]) {
      seen[c] = true;
      origin[c] = glm::dvec3(positions[tri.x]);
    }
    const glm::dvec3 a = glm::dvec3(positions[tri.x]) - origin[c];
    const glm::dvec3 b = glm::dvec3(positions[tri.y]) - origin[c];
    const glm::dvec3 d = glm::dvec3(positions[tri.z]) - origin[c];
    volume[c] += glm::dot(a, glm::cross(b, d)) / 6.0;
  }
  return volume;
}

void requireSize(size_t got, size_t expected, const char* what) {
  if (got != expected)
    throw std::invalid_argument(std::string("quality metrics: ") + what + " has " +
                                std::to_string(got) + " positions, expected " +
                                std::to_string(expected));
}

}  // namespace

size_t QualityRest::closedComponentCount() const {
  return static_cast<size_t>(std::count(componentClosed.begin(), componentClosed.end(), true));
}

QualityRest makeQualityRest(const Rig& rig) {
  QualityRest rest;
  rest.vertexCount = rig.vertexCount();
  rest.diagonal = rig.boundingDiagonal();
  rest.triangles = rig.triangles;
  requireSize(rig.welding.toWelded.size(), rig.vertexCount(), "the welding");
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  rest.weldedTriangles = mesh->triangles;
  rest.representative = mesh->representative;
  rest.edges = mesh->edges;
  rest.triangleComponent = mesh->triangleComponent;
  rest.componentClosed = mesh->componentClosed;
  rest.restEdgeLengths.reserve(rest.edges.size());
  for (const glm::uvec2& e : rest.edges)
    rest.restEdgeLengths.push_back(
        glm::distance(glm::dvec3(rig.restPositions[rest.representative[e.x]]),
                      glm::dvec3(rig.restPositions[rest.representative[e.y]])));

  rest.restComponentVolume = componentVolumes(rest, rig.restPositions);
  for (size_t c = 0; c < rest.componentCount(); ++c)
    if (rest.componentClosed[c]) rest.restClosedVolume += rest.restComponentVolume[c];

  rest.restIntersections =
      intersectingTrianglePairs(rig.restPositions, rest.triangles, rest.weldedTriangles);
  return rest;
}

double signedVolume(const std::vector<glm::vec3>& positions,
                    const std::vector<glm::uvec3>& triangles) {
  if (triangles.empty()) return 0.0;
  const glm::dvec3 o(positions[triangles.front().x]);
  double v = 0.0;
  for (const glm::uvec3& t : triangles) {
    const glm::dvec3 a = glm::dvec3(positions[t.x]) - o, b = glm::dvec3(positions[t.y]) - o,
                     c = glm::dvec3(positions[t.z]) - o;
    v += glm::dot(a, glm::cross(b, c));
  }
  return v / 6.0;
}

DisplacementStats measureDisplacement(const std::vector<glm::vec3>& posed,
                                      const std::vector<glm::vec3>& reference, float diagonal) {
  requireSize(reference.size(), posed.size(), "the reference");
  DisplacementStats s;
  double sum = 0.0;
  for (size_t v = 0; v < posed.size(); ++v) {
    const double d = glm::distance(glm::dvec3(posed[v]), glm::dvec3(reference[v]));
    s.max = std::max(s.max, d);
    sum += d;
  }
  s.mean = posed.empty() ? 0.0 : sum / static_cast<double>(posed.size());
  if (diagonal > 0.0f) {
    s.maxRelative = s.max / diagonal;
    s.meanRelative = s.mean / diagonal;
  }
  return s;
}

std::vector<TrianglePair> newIntersectingPairs(const QualityRest& rest,
                                               const std::vector<glm::vec3>& posed) {
  requireSize(posed.size(), rest.vertexCount, "the posed mesh");
  std::vector<TrianglePair> pairs =
      intersectingTrianglePairs(posed, rest.triangles, rest.weldedTriangles);
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                             [&](const TrianglePair& p) {
                               return std::binary_search(rest.restIntersections.begin(),
                                                         rest.restIntersections.end(), p);
                             }),
              pairs.end());
  return pairs;
}

QualityMetrics measureQuality(const QualityRest& rest, const std::vector<glm::vec3>& posed,
                              const std::vector<glm::vec3>& reference) {
  requireSize(posed.size(), rest.vertexCount, "the posed mesh");
  QualityMetrics m;

  const std::vector<double> volume = componentVolumes(rest, posed);
  bool anyClosed = false;
  for (size_t c = 0; c < rest.componentCount(); ++c)
    if (rest.componentClosed[c]) {
      anyClosed = true;
      m.closedVolume += volume[c];
    }
  if (anyClosed && rest.restClosedVolume != 0.0)
    m.volumeRatio = m.closedVolume / rest.restClosedVolume;

  m.selfIntersections = newIntersectingPairs(rest, posed).size();

  size_t counted = 0;
  double sum = 0.0;
  for (size_t e = 0; e < rest.edges.size(); ++e) {
    const double l0 = rest.restEdgeLengths[e];
    if (!(l0 > 0.0)) continue;
    const double l = glm::distance(glm::dvec3(posed[rest.representative[rest.edges[e].x]]),
                                   glm::dvec3(posed[rest.representative[rest.edges[e].y]]));
    const double d = std::abs(l / l0 - 1.0);
    sum += d;
    m.maxEdgeDistortion = std::max(m.maxEdgeDistortion, d);
    ++counted;
  }
  m.meanEdgeDistortion = counted > 0 ? sum / static_cast<double>(counted) : 0.0;

  if (!reference.empty()) m.displacement = measureDisplacement(posed, reference, rest.diagonal);
  return m;
}

double frameJitter(const QualityRest& rest, const std::vector<glm::vec3>& x0,
                   const std::vector<glm::vec3>& x1, const std::vector<glm::vec3>& x2) {
  requireSize(x0.size(), rest.vertexCount, "the first frame");
  requireSize(x1.size(), rest.vertexCount, "the second frame");
  requireSize(x2.size(), rest.vertexCount, "the third frame");
  double worst = 0.0;
  for (const uint32_t v : rest.representative)
    worst = std::max(worst,
                     glm::length(glm::dvec3(x2[v]) - 2.0 * glm::dvec3(x1[v]) + glm::dvec3(x0[v])));
  return rest.diagonal > 0.0f ? worst / rest.diagonal : 0.0;
}

QualitySummary summariseQuality(const std::vector<QualityMetrics>& frames) {
  QualitySummary s;
  s.frames = frames.size();
  if (frames.empty()) return s;
  double volumeSum = 0.0, volumeErrorSum = 0.0, pairSum = 0.0, edgeSum = 0.0, dispMeanSum = 0.0;
  size_t volumeFrames = 0, dispFrames = 0, jitterFrames = 0;
  double jitterSum = 0.0;
  DisplacementStats disp;
  for (const QualityMetrics& m : frames) {
    if (m.volumeRatio) {
      volumeSum += *m.volumeRatio;
      volumeErrorSum += std::abs(*m.volumeRatio - 1.0);
      ++volumeFrames;
      if (!s.worstVolumeRatio ||
          std::abs(*m.volumeRatio - 1.0) > std::abs(*s.worstVolumeRatio - 1.0))
        s.worstVolumeRatio = m.volumeRatio;
    }
    pairSum += static_cast<double>(m.selfIntersections);
    s.maxSelfIntersections = std::max(s.maxSelfIntersections, m.selfIntersections);
    edgeSum += m.meanEdgeDistortion;
    s.maxEdgeDistortion = std::max(s.maxEdgeDistortion, m.maxEdgeDistortion);
    if (m.displacement) {
      disp.max = std::max(disp.max, m.displacement->max);
      disp.maxRelative = std::max(disp.maxRelative, m.displacement->maxRelative);
      dispMeanSum += m.displacement->mean;
      disp.meanRelative += m.displacement->meanRelative;
      ++dispFrames;
    }
    if (m.jitter) {
      s.maxJitter = std::max(s.maxJitter.value_or(0.0), *m.jitter);
      jitterSum += *m.jitter;
      ++jitterFrames;
    }
  }
  if (jitterFrames > 0) s.meanJitter = jitterSum / static_cast<double>(jitterFrames);
  const double n = static_cast<double>(frames.size());
  if (volumeFrames > 0) {
    s.meanVolumeRatio = volumeSum / static_cast<double>(volumeFrames);
    s.meanVolumeError = volumeErrorSum / static_cast<double>(volumeFrames);
  }
  s.meanSelfIntersections = pairSum / n;
  s.meanEdgeDistortion = edgeSum / n;
  if (dispFrames > 0) {
    disp.mean = dispMeanSum / static_cast<double>(dispFrames);
    disp.meanRelative /= static_cast<double>(dispFrames);
    s.displacement = disp;
  }
  return s;
}

std::vector<QualityMetrics> measureSequence(const QualityRest& rest, const std::vector<int>& frames,
                                            const PoseAtFrame& poseAt, Deformer& method,
                                            Deformer* reference, Progress& progress) {
  std::vector<QualityMetrics> out;
  out.reserve(frames.size());
  // The jitter is of the displacement from the reference when there is one: the animation's
  // own acceleration (a hand swung fast) is in both and leaves the correction's.
  std::vector<glm::vec3> ref, before, last, now;  // the two frames before this one, and this
  playFrames(("quality " + method.name()).c_str(), frames, poseAt, method,
             [&](size_t i, const std::vector<glm::vec3>& posed) {
               ref.clear();
               if (reference != nullptr) reference->deformFrame(frames[i], poseAt, ref);
               out.push_back(measureQuality(rest, posed, ref));
               now = posed;
               if (reference != nullptr)
                 for (size_t v = 0; v < now.size(); ++v)
                   now[v] -= ref[v];
               if (i >= 2) out.back().jitter = frameJitter(rest, before, last, now);
               before.swap(last);
               last.swap(now);
             },
             progress);
  progress.end();
  return out;
}

}  // namespace isoskin
