#include "isoskin/rig/default_rig.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "isoskin/base/error.h"
#include "isoskin/rig/rest_mesh.h"

namespace isoskin {
namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = glm::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

/// A clip that rotates `joint` about `axis` from 0 to `degrees`, keyed every tenth.
AnimationClip rotationClip(const std::string& name, int joint, const glm::vec3& axis, float degrees,
                           float seconds) {
  AnimationClip clip;
  clip.name = name;
  clip.duration = seconds;
  NodeChannel ch;
  ch.node = joint;
  constexpr int kKeys = 11;
  for (int k = 0; k < kKeys; ++k) {
    const float s = static_cast<float>(k) / (kKeys - 1);
    ch.rotation.times.push_back(s * seconds);
    ch.rotation.values.push_back(glm::angleAxis(glm::radians(s * degrees), axis));
  }
  clip.channels.push_back(ch);
  return clip;
}

}  // namespace

Rig makeArmRig(const ArmRigParams& p) {
  if (!(p.radius > 0.0f) || !(p.length > 0.0f) || p.rings < 2 || p.segments < 3 ||
      !(p.blendWidth > 0.0f) || p.blendWidth > p.length || !(p.clipSeconds > 0.0f))
    throw InputError("default rig",
                     "invalid arm parameters (radius, length, rings >= 2, "
                     "segments >= 3, 0 < blend width <= length, clip seconds > 0)");
  Rig rig;
  rig.name = "default arm";
  const float elbow = 0.5f * p.length;
  const uint32_t segs = static_cast<uint32_t>(p.segments);
  const uint32_t rings = static_cast<uint32_t>(p.rings);
  const float twoPi = 6.283185307179586f;

  for (uint32_t k = 0; k < rings; ++k) {
    const float z = p.length * static_cast<float>(k) / static_cast<float>(rings - 1);
    for (uint32_t i = 0; i < segs; ++i) {
      const float a = twoPi * static_cast<float>(i) / static_cast<float>(segs);
      rig.restPositions.emplace_back(p.radius * std::cos(a), p.radius * std::sin(a), z);
    }
  }
  const uint32_t bottom = rings * segs, top = bottom + 1;
  rig.restPositions.emplace_back(0.0f, 0.0f, 0.0f);
  rig.restPositions.emplace_back(0.0f, 0.0f, p.length);

  for (uint32_t k = 0; k + 1 < rings; ++k)
    for (uint32_t i = 0; i < segs; ++i) {
      const uint32_t a = k * segs + i, b = k * segs + (i + 1) % segs;
      const uint32_t c = b + segs, d = a + segs;
      rig.triangles.emplace_back(a, b, c);
      rig.triangles.emplace_back(a, c, d);
    }
  const uint32_t last = (rings - 1) * segs;
  for (uint32_t i = 0; i < segs; ++i) {
    rig.triangles.emplace_back(bottom, (i + 1) % segs, i);
    rig.triangles.emplace_back(top, last + i, last + (i + 1) % segs);
  }

  const char* names[] = {"shoulder", "elbow", "wrist"};
  for (int j = 0; j < 3; ++j) {
    Node node;
    node.name = names[j];
    node.parent = j - 1;
    node.restLocal.translation = glm::vec3(0.0f, 0.0f, j == 0 ? 0.0f : elbow);
    rig.nodes.push_back(node);
    Joint joint;
    joint.name = names[j];
    joint.node = j;
    joint.parent = j - 1;
    joint.inverseBind =
        glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -elbow * static_cast<float>(j)));
    rig.joints.push_back(joint);
  }

  SparseWeights& w = rig.weights;
  for (const glm::vec3& v : rig.restPositions) {
    const float lower = smoothstep(elbow - 0.5f * p.blendWidth, elbow + 0.5f * p.blendWidth, v.z);
    if (lower < 1.0f) {
      w.joints.push_back(0);
      w.weights.push_back(1.0f - lower);
    }
    if (lower > 0.0f) {
      w.joints.push_back(1);
      w.weights.push_back(lower);
    }
    w.offsets.push_back(static_cast<uint32_t>(w.joints.size()));
  }

  rig.clips.push_back(rotationClip("bend", 1, {1, 0, 0}, p.bendDegrees, p.clipSeconds));
  rig.clips.push_back(rotationClip("twist", 1, {0, 0, 1}, p.twistDegrees, p.clipSeconds));
  rig.clips.push_back(rotationClip("fold", 1, {1, 0, 0}, p.foldDegrees, p.clipSeconds));
  rig.meshes.push_back({"arm", 0, static_cast<uint32_t>(rig.vertexCount()), 0,
                        static_cast<uint32_t>(rig.triangles.size())});
  std::vector<std::string> none;  // a closed manifold tube: no topology warnings
  weldAndBuildMesh(rig, none);
  validateRig(rig, "default rig");
  return rig;
}

}  // namespace isoskin
