#include "frame_normals.h"

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "isoskin/rig/rest_mesh.h"
#include "isoskin/rig/vertex_normals.h"

namespace isoskin {
namespace {

glm::vec3 unitOr(const glm::vec3& n, const glm::vec3& fallback) {
  const float len = glm::length(n);
  return len > 1e-12f && std::isfinite(len) ? n / len : fallback;
}

/// The shortest rotation taking unit `a` to unit `b` (none when they are opposite: a frame that
/// flips a normal has no preferred axis, and the rest normal is kept).
glm::quat turnBetween(const glm::vec3& a, const glm::vec3& b) {
  const float c = glm::dot(a, b);
  if (c < -0.999999f) return glm::quat(1, 0, 0, 0);
  const glm::vec3 axis = glm::cross(a, b);
  return glm::normalize(glm::quat(1.0f + c, axis.x, axis.y, axis.z));
}

}  // namespace

FrameNormals::FrameNormals(const Rig& rig) : rig_(rig) {
  const std::shared_ptr<const RestMesh> mesh = restMeshOf(rig);
  welded_ = mesh->triangles;
  representative_ = mesh->representative;
  weldedRest_ = mesh->normals;
  // Without the file's normals, those of its own (unwelded) triangles: flat where the file
  // shares no vertex between faces (Fox.glb), as a glTF viewer would shade it.
  rest_ = rig.surface.normals.size() == rig.vertexCount()
              ? rig.surface.normals
              : unitVertexNormals(rig.restPositions, rig.triangles);
  for (size_t v = 0; v < rest_.size(); ++v)
    rest_[v] = unitOr(rest_[v], unitOr(weldedRest_[rig.welding.toWelded[v]], glm::vec3(0, 0, 1)));
}

std::vector<glm::vec3> FrameNormals::posed(const std::vector<glm::vec3>& positions) const {
  std::vector<glm::vec3> welded(representative_.size());
  for (size_t w = 0; w < welded.size(); ++w)
    welded[w] = positions[representative_[w]];
  const std::vector<glm::vec3> now = unitVertexNormals(welded, welded_);
  std::vector<glm::vec3> out(positions.size());
  for (size_t v = 0; v < out.size(); ++v) {
    const uint32_t w = rig_.welding.toWelded[v];
    const bool known = glm::length(weldedRest_[w]) > 0.5f && glm::length(now[w]) > 0.5f;
    const glm::quat turn = known ? turnBetween(weldedRest_[w], now[w]) : glm::quat(1, 0, 0, 0);
    out[v] = unitOr(turn * rest_[v], rest_[v]);
  }
  return out;
}

}  // namespace isoskin
