#include "isoskin/skinning/delta_mush.h"

#include <cmath>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/vertex_normals.h"
#include "isoskin/skinning/skinning.h"

namespace isoskin {
namespace {

/// An orthonormal frame (columns: tangent, bitangent, normal) at a vertex of the smoothed
/// mesh. `normal` is the unnormalised area-weighted normal; the tangent points toward the
/// first neighbour whose direction is not along the normal. Degenerate cases fall back to
/// fixed axes, the same way at rest and when posed.
glm::dmat3 localFrame(const glm::dvec3& p, const glm::dvec3& normal, const uint32_t* ring,
                      size_t ringSize, const std::vector<glm::dvec3>& positions) {
  const double nl = glm::length(normal);
  if (!(nl > 0.0) || !std::isfinite(nl)) return glm::dmat3(1.0);
  const glm::dvec3 n = normal / nl;
  for (size_t k = 0; k < ringSize; ++k) {
    const glm::dvec3 d = positions[ring[k]] - p;
    const glm::dvec3 t = d - glm::dot(d, n) * n;
    const double tl = glm::length(t);
    if (tl > 1e-9 * glm::length(d) && tl > 0.0) {
      const glm::dvec3 tu = t / tl;
      return glm::dmat3(tu, glm::cross(n, tu), n);
    }
  }
  // No usable neighbour: the axis least aligned with the normal, made perpendicular.
  const glm::dvec3 a = glm::abs(n);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                          : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  const glm::dvec3 tu = glm::normalize(axis - glm::dot(axis, n) * n);
  return glm::dmat3(tu, glm::cross(n, tu), n);
}

}  // namespace

void smoothUniform(const VertexRows& neighbours, int iterations, float step,
                   std::vector<glm::dvec3>& positions) {
  std::vector<glm::dvec3> next(positions.size());
  const double lambda = step;
  for (int it = 0; it < iterations; ++it) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, positions.size(), 1024),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t v = range.begin(); v != range.end(); ++v) {
                          const uint32_t b = neighbours.offsets[v], e = neighbours.offsets[v + 1];
                          if (b == e) {
                            next[v] = positions[v];
                            continue;
                          }
                          glm::dvec3 mean(0.0);
                          for (uint32_t k = b; k < e; ++k)
                            mean += positions[neighbours.ids[k]];
                          mean /= static_cast<double>(e - b);
                          next[v] = positions[v] + lambda * (mean - positions[v]);
                        }
                      });
    positions.swap(next);
  }
}

DeltaMushDeformer::DeltaMushDeformer(const Rig& rig, const DeltaMushParams& params)
    : rig_(rig), params_(params) {
  if (params.iterations < 0 || params.iterations > 10000)
    throw InputError("delta mush",
                     "iterations must be in 0..10000, got " + std::to_string(params.iterations));
  if (!(params.step > 0.0f) || params.step > 1.0f)
    throw InputError("delta mush", "step must be in (0, 1], got " + std::to_string(params.step));
  mesh_ = restMeshOf(rig);
  const std::vector<glm::dvec3> rest(mesh_->positions.begin(), mesh_->positions.end());
  const size_t welded = rest.size();
  std::vector<glm::dvec3> smoothed = rest;
  const std::vector<glm::dmat3> frames = smoothAndFrame(smoothed);
  deltas_.resize(welded);
  for (size_t w = 0; w < welded; ++w)
    deltas_[w] = glm::transpose(frames[w]) * (rest[w] - smoothed[w]);
}

std::vector<glm::dmat3> DeltaMushDeformer::smoothAndFrame(std::vector<glm::dvec3>& welded) const {
  const VertexRows& rings = mesh_->neighbours;
  smoothUniform(rings, params_.iterations, params_.step, welded);
  std::vector<glm::dvec3> normals;
  vertexNormalSums(welded, mesh_->triangles, normals);
  std::vector<glm::dmat3> frames(welded.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, welded.size(), 1024),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t v = range.begin(); v != range.end(); ++v) {
                        const uint32_t b = rings.offsets[v], e = rings.offsets[v + 1];
                        frames[v] =
                            localFrame(welded[v], normals[v], rings.ids.data() + b, e - b, welded);
                      }
                    });
  return frames;
}

void DeltaMushDeformer::deform(const Pose& pose, std::vector<glm::vec3>& out) {
  skinLbs(rig_, skinningMatrices(rig_, pose), skinned_);
  const std::vector<uint32_t>& representative = mesh_->representative;
  const size_t welded = representative.size();
  std::vector<glm::dvec3> p(welded);
  for (size_t w = 0; w < welded; ++w)
    p[w] = glm::dvec3(skinned_[representative[w]]);
  const std::vector<glm::dmat3> frames = smoothAndFrame(p);
  for (size_t w = 0; w < welded; ++w)
    p[w] += frames[w] * deltas_[w];
  out.resize(rig_.vertexCount());
  for (size_t v = 0; v < out.size(); ++v)
    out[v] = glm::vec3(p[rig_.welding.toWelded[v]]);
}

}  // namespace isoskin
