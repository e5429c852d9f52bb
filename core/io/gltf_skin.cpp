#include "gltf_skin.h"

#include <algorithm>
#include <cmath>

namespace isoskin {
namespace {

using nlohmann::json;

/// M = sum_j w_j S_j of vertex v, in double.
glm::dmat4 blended(const Rig& rig, const std::vector<glm::mat4>& skinning, size_t v) {
  glm::dmat4 m(0.0);
  const SparseWeights& w = rig.weights;
  for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k)
    m += static_cast<double>(w.weights[k]) * glm::dmat4(skinning[w.joints[k]]);
  return m;
}

glm::vec3 roundedToZero(const glm::dvec3& d, float zero) {
  return glm::length(d) < static_cast<double>(zero) ? glm::vec3(0.0f) : glm::vec3(d);
}

json trs(const Transform& t) {
  json node = json::object();
  if (t.translation != glm::vec3(0.0f))
    node["translation"] = {t.translation.x, t.translation.y, t.translation.z};
  const glm::quat q = glm::normalize(t.rotation);
  if (q != glm::quat(1, 0, 0, 0)) node["rotation"] = {q.x, q.y, q.z, q.w};
  if (t.scale != glm::vec3(1.0f)) node["scale"] = {t.scale.x, t.scale.y, t.scale.z};
  return node;
}

}  // namespace

SkinCorrector::SkinCorrector(const Rig& rig) : rig_(rig), zero_(1e-7f * rig.boundingDiagonal()) {}

void SkinCorrector::frame(const Pose& pose, const std::vector<glm::vec3>& positions,
                          const std::vector<glm::vec3>& normals,
                          const std::vector<glm::vec3>& restNormals, std::vector<glm::vec3>& dp,
                          std::vector<glm::vec3>& dn, double& maxError,
                          size_t& nearSingular) const {
  const std::vector<glm::mat4> skinning = skinningMatrices(rig_, pose);
  for (size_t v = 0; v < positions.size(); ++v) {
    const glm::dmat4 m = blended(rig_, skinning, v);
    const glm::dmat3 a(m);
    const glm::dvec3 b(rig_.restPositions[v]);
    const glm::dvec3 lbs = glm::dvec3(m * glm::dvec4(b, 1.0));
    // det A against a rigid map of the same size: (|A|_F / sqrt 3)^3.
    const double size =
        std::sqrt((glm::dot(a[0], a[0]) + glm::dot(a[1], a[1]) + glm::dot(a[2], a[2])) / 3.0);
    const double det = glm::determinant(a);
    if (!(std::abs(det) > 1e-2 * size * size * size)) ++nearSingular;
    const glm::dmat3 inv = std::abs(det) > 1e-300 ? glm::inverse(a) : glm::dmat3(1.0);
    dp[v] = roundedToZero(inv * (glm::dvec3(positions[v]) - lbs), zero_);
    const glm::dvec3 played = glm::dvec3(m * glm::dvec4(b + glm::dvec3(dp[v]), 1.0));
    maxError = std::max(maxError, glm::length(played - glm::dvec3(positions[v])));
    const glm::dvec3 back = inv * glm::dvec3(normals[v]);
    const double len = glm::length(back);
    const glm::vec3 target = len > 0.0 ? glm::vec3(back / len) : restNormals[v];
    dn[v] = roundedToZero(glm::dvec3(target - restNormals[v]), 1e-7f);
  }
}

void addSkinAttributes(GltfBuilder& gltf, const Rig& rig, const SourceMesh& mesh,
                       json& attributes) {
  const SparseWeights& w = rig.weights;
  size_t most = 1;
  for (uint32_t v = mesh.firstVertex; v < mesh.firstVertex + mesh.vertexCount; ++v)
    most = std::max<size_t>(most, w.influenceCount(v));
  const size_t sets = (most + 3) / 4;
  std::vector<std::vector<uint16_t>> joints(sets);
  std::vector<std::vector<float>> weights(sets);
  for (uint32_t v = mesh.firstVertex; v < mesh.firstVertex + mesh.vertexCount; ++v) {
    std::vector<std::pair<float, uint32_t>> in;
    double sum = 0.0;
    for (uint32_t k = w.offsets[v]; k < w.offsets[v + 1]; ++k) {
      in.emplace_back(w.weights[k], w.joints[k]);
      sum += w.weights[k];
    }
    std::sort(in.begin(), in.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    for (size_t slot = 0; slot < 4 * sets; ++slot) {
      const bool used = slot < in.size();
      joints[slot / 4].push_back(used ? static_cast<uint16_t>(in[slot].second) : 0);
      weights[slot / 4].push_back(used ? static_cast<float>(in[slot].first / sum) : 0.0f);
    }
  }
  for (size_t s = 0; s < sets; ++s) {
    attributes["JOINTS_" + std::to_string(s)] = gltf.addJoints(joints[s], rig.joints.size() <= 256);
    attributes["WEIGHTS_" + std::to_string(s)] = gltf.addFloats(weights[s], "VEC4", false, 34962);
  }
}

size_t addSkeleton(GltfBuilder& gltf, const Rig& rig, const std::vector<Pose>& poses,
                   const std::vector<float>& times, json& samplers, json& channels) {
  json& doc = gltf.doc();
  json nodes = json::array(), roots = json::array();
  for (size_t i = 0; i < rig.nodes.size(); ++i) {
    json node = trs(rig.nodes[i].restLocal);
    node["name"] = rig.nodes[i].name;
    nodes.push_back(node);
    if (rig.nodes[i].parent < 0)
      roots.push_back(i);
    else
      nodes[static_cast<size_t>(rig.nodes[i].parent)]["children"].push_back(i);
  }
  const size_t meshNode = nodes.size();
  nodes.push_back({{"name", rig.name.empty() ? "isoskin" : rig.name}, {"mesh", 0}, {"skin", 0}});
  roots.push_back(meshNode);
  doc["nodes"] = nodes;
  doc["scenes"] = json::array({{{"nodes", roots}}});

  std::vector<float> ibm;
  json joints = json::array();
  for (const Joint& j : rig.joints) {
    joints.push_back(j.node);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        ibm.push_back(j.inverseBind[c][r]);  // column-major, as glTF stores matrices
  }
  doc["skins"] = json::array(
      {{{"joints", joints}, {"inverseBindMatrices", gltf.addFloats(ibm, "MAT4", false)}}});

  long input = -1;  // the key times' accessor, made with the first channel
  for (size_t i = 0; i < rig.nodes.size(); ++i) {
    const Transform& rest = rig.nodes[i].restLocal;
    std::vector<float> t, r, s;
    bool moveT = false, moveR = false, moveS = false;
    glm::quat previous = rest.rotation;
    for (const Pose& pose : poses) {
      const Transform& p = pose.local[i];
      glm::quat q = glm::normalize(p.rotation);
      if (glm::dot(q, previous) < 0.0f) q = -q;  // the same rotation, on the shortest path
      previous = q;
      t.insert(t.end(), {p.translation.x, p.translation.y, p.translation.z});
      r.insert(r.end(), {q.x, q.y, q.z, q.w});
      s.insert(s.end(), {p.scale.x, p.scale.y, p.scale.z});
      moveT = moveT || p.translation != rest.translation;
      moveR = moveR || p.rotation != rest.rotation;
      moveS = moveS || p.scale != rest.scale;
    }
    const auto channel = [&](const std::vector<float>& values, const char* type, const char* path) {
      if (input < 0) input = static_cast<long>(gltf.addFloats(times, "SCALAR", true));
      samplers.push_back({{"input", input},
                          {"output", gltf.addFloats(values, type, false)},
                          {"interpolation", "LINEAR"}});
      channels.push_back(
          {{"sampler", samplers.size() - 1}, {"target", {{"node", i}, {"path", path}}}});
    };
    if (moveT) channel(t, "VEC3", "translation");
    if (moveR) channel(r, "VEC4", "rotation");
    if (moveS) channel(s, "VEC3", "scale");
  }
  return meshNode;
}

}  // namespace isoskin
