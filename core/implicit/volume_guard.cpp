#include "isoskin/implicit/volume_guard.h"

#include <cmath>
#include <stdexcept>

namespace isoskin {
namespace {

double volumeOf(const std::vector<glm::uvec3>& triangles, const std::vector<glm::dvec3>& p) {
  double six = 0.0;  // six times the signed volume (divergence theorem)
  for (const glm::uvec3& c : triangles) {
    six += glm::dot(p[c.x], glm::cross(p[c.y], p[c.z]));
  }
  return six / 6.0;
}

}  // namespace

VolumeGuard::VolumeGuard(const RestMesh& mesh) {
  std::vector<int> closedIndex(mesh.componentClosed.size(), -1);
  for (size_t c = 0; c < mesh.componentClosed.size(); ++c)
    if (mesh.componentClosed[c]) {
      closedIndex[c] = static_cast<int>(triangles_.size());
      triangles_.emplace_back();
    }
  component_.assign(mesh.positions.size(), -1);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int k = closedIndex[mesh.triangleComponent[t]];
    if (k < 0) continue;
    const glm::uvec3 c = mesh.triangles[t];
    triangles_[k].push_back(c);
    component_[c.x] = component_[c.y] = component_[c.z] = k;
  }
  std::vector<glm::dvec3> rest(mesh.positions.begin(), mesh.positions.end());
  for (const std::vector<glm::uvec3>& tris : triangles_)
    restVolume_.push_back(volumeOf(tris, rest));
}

void VolumeGuard::apply(const std::vector<glm::dvec3>& base, const std::vector<bool>& held,
                        std::vector<glm::dvec3>& positions) const {
  const size_t n = positions.size();
  if (base.size() != n || held.size() != n || n != component_.size())
    throw std::invalid_argument("VolumeGuard::apply: one base position and flag per welded vertex");
  std::vector<double> deficit(triangles_.size(), 0.0);
  bool any = false;
  for (size_t k = 0; k < triangles_.size(); ++k) {
    deficit[k] = restVolume_[k] - volumeOf(triangles_[k], positions);
    any = any || deficit[k] > 0.0;
  }
  if (!any) return;

  // Area-weighted normals of the base skin (smooth where the correction may have creased it).
  std::vector<glm::dvec3> areaNormal(n, glm::dvec3(0.0));
  for (size_t k = 0; k < triangles_.size(); ++k) {
    if (deficit[k] <= 0.0) continue;
    for (const glm::uvec3& c : triangles_[k]) {
      const glm::dvec3 a = glm::cross(base[c.y] - base[c.x], base[c.z] - base[c.x]);
      areaNormal[c.x] += a;
      areaNormal[c.y] += a;
      areaNormal[c.z] += a;
    }
  }
  std::vector<glm::dvec3> inward(n, glm::dvec3(0.0));  // r_v, zero where nothing is undone
  for (size_t v = 0; v < n; ++v) {
    const int k = component_[v];
    if (k < 0 || deficit[k] <= 0.0 || held[v]) continue;
    const double len = glm::length(areaNormal[v]);
    if (len == 0.0) continue;
    const glm::dvec3 u = areaNormal[v] / len;
    const double along = glm::dot(positions[v] - base[v], u);
    if (along < 0.0) inward[v] = -along * u;
  }

  const std::vector<glm::dvec3> start = positions;
  for (size_t k = 0; k < triangles_.size(); ++k) {
    if (deficit[k] <= 0.0) continue;
    const std::vector<glm::uvec3>& tris = triangles_[k];
    // Volume as a function of t; V(t) is a cubic, increasing near t = 0 for r along the normals.
    auto volumeAt = [&](double t) {
      std::vector<glm::dvec3>& p = positions;
      for (const glm::uvec3& c : tris)
        for (uint32_t v : {c.x, c.y, c.z})
          p[v] = start[v] + t * inward[v];
      return volumeOf(tris, p);
    };
    const double target = restVolume_[k];
    if (volumeAt(1.0) <= target) continue;  // all of it undone (positions are at t = 1)
    // Secant steps between t = 0 (below the target) and t = 1 (above it).
    double lo = 0.0, vlo = target - deficit[k], hi = 1.0, vhi = volumeAt(1.0);
    double t = 0.0;
    for (int step = 0; step < 20; ++step) {
      t = lo + (target - vlo) * (hi - lo) / (vhi - vlo);
      const double vt = volumeAt(t);
      if (std::abs(vt - target) <= 1e-9 * std::abs(target)) break;
      if (vt < target) {
        lo = t;
        vlo = vt;
      } else {
        hi = t;
        vhi = vt;
      }
    }
    volumeAt(t);
  }
}

}  // namespace isoskin
