#include "isoskin/rig/pose.h"

#include <cmath>
#include <cstdio>

#include "isoskin/base/error.h"

namespace isoskin {

Pose restPose(const Rig& rig) {
  Pose pose;
  pose.local.reserve(rig.nodes.size());
  for (const Node& n : rig.nodes)
    pose.local.push_back(n.restLocal);
  return pose;
}

Pose clipPose(const Rig& rig, const AnimationClip& clip, float seconds) {
  Pose pose = restPose(rig);
  for (const NodeChannel& ch : clip.channels) {
    Transform& t = pose.local[static_cast<size_t>(ch.node)];
    t.translation = sampleTrack(ch.translation, seconds, t.translation);
    t.rotation = sampleTrack(ch.rotation, seconds, t.rotation);
    t.scale = sampleTrack(ch.scale, seconds, t.scale);
  }
  return pose;
}

void applyRotations(const Rig& rig, const JointRotations& rotations, Pose& pose) {
  for (const auto& [joint, q] : rotations) {
    Transform& t = pose.local[static_cast<size_t>(rig.joints[static_cast<size_t>(joint)].node)];
    t.rotation = glm::normalize(t.rotation * q);
  }
}

JointRotations parseJointRotations(const Rig& rig, const std::vector<std::string>& specs) {
  JointRotations out;
  for (const std::string& spec : specs) {
    const size_t eq = spec.rfind('=');
    const std::string bad = "'" + spec + "' is not NAME=RX,RY,RZ (degrees)";
    if (eq == std::string::npos || eq == 0) throw InputError("--rotate", bad);
    const int joint = rig.findJoint(spec.substr(0, eq));
    if (joint < 0) throw InputError("--rotate", "no joint named '" + spec.substr(0, eq) + "'");
    double deg[3];
    char tail = 0;
    if (std::sscanf(spec.c_str() + eq + 1, "%lf,%lf,%lf%c", &deg[0], &deg[1], &deg[2], &tail) !=
            3 ||
        !std::isfinite(deg[0]) || !std::isfinite(deg[1]) || !std::isfinite(deg[2]))
      throw InputError("--rotate", bad);
    const glm::quat q = glm::angleAxis(glm::radians(float(deg[2])), glm::vec3(0, 0, 1)) *
                        glm::angleAxis(glm::radians(float(deg[1])), glm::vec3(0, 1, 0)) *
                        glm::angleAxis(glm::radians(float(deg[0])), glm::vec3(1, 0, 0));
    out.emplace_back(joint, q);
  }
  return out;
}

std::vector<glm::mat4> globalTransforms(const Rig& rig, const Pose& pose) {
  std::vector<glm::mat4> node(rig.nodes.size());
  for (size_t n = 0; n < rig.nodes.size(); ++n) {
    const int parent = rig.nodes[n].parent;
    node[n] = parent < 0 ? pose.local[n].matrix()
                         : node[static_cast<size_t>(parent)] * pose.local[n].matrix();
  }
  std::vector<glm::mat4> g(rig.joints.size());
  for (size_t j = 0; j < rig.joints.size(); ++j)
    g[j] = node[static_cast<size_t>(rig.joints[j].node)];
  return g;
}

std::vector<glm::mat4> skinningMatrices(const Rig& rig, const Pose& pose) {
  std::vector<glm::mat4> s = globalTransforms(rig, pose);
  for (size_t j = 0; j < s.size(); ++j)
    s[j] = s[j] * rig.joints[j].inverseBind;
  return s;
}

std::vector<glm::mat4> bindTransforms(const Rig& rig) {
  std::vector<glm::mat4> b;
  b.reserve(rig.joints.size());
  for (const Joint& j : rig.joints)
    b.push_back(glm::inverse(j.inverseBind));
  return b;
}

}  // namespace isoskin
