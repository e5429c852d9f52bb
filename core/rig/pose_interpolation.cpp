#include "isoskin/rig/pose_interpolation.h"

#include <algorithm>
#include <cmath>

namespace isoskin {

Pose bindPose(const Rig& rig) {
  const std::vector<glm::mat4> bind = bindTransforms(rig);
  std::vector<int> jointOf(rig.nodes.size(), -1);
  for (size_t j = 0; j < rig.joints.size(); ++j)
    jointOf[static_cast<size_t>(rig.joints[j].node)] = static_cast<int>(j);
  // Parents come first, so each parent's bind-time global is final before its children's.
  std::vector<glm::mat4> global(rig.nodes.size());
  for (size_t n = 0; n < rig.nodes.size(); ++n) {
    const int parent = rig.nodes[n].parent;
    if (jointOf[n] >= 0)
      global[n] = bind[static_cast<size_t>(jointOf[n])];
    else
      global[n] = parent < 0
                      ? rig.nodes[n].restLocal.matrix()
                      : global[static_cast<size_t>(parent)] * rig.nodes[n].restLocal.matrix();
  }
  Pose pose;
  pose.local.resize(rig.nodes.size());
  for (size_t n = 0; n < rig.nodes.size(); ++n) {
    const int parent = rig.nodes[n].parent;
    const glm::mat4 local =
        parent < 0 ? global[n] : glm::inverse(global[static_cast<size_t>(parent)]) * global[n];
    pose.local[n] = Transform::fromMatrix(local);
  }
  return pose;
}

double largestTurnDegrees(const Pose& a, const Pose& b) {
  double most = 0.0;
  for (size_t n = 0; n < a.local.size() && n < b.local.size(); ++n) {
    const double d = std::min(
        1.0, std::abs(static_cast<double>(glm::dot(a.local[n].rotation, b.local[n].rotation))));
    most = std::max(most, 2.0 * std::acos(d));
  }
  return glm::degrees(most);
}

Pose interpolatePose(const Pose& a, const Pose& b, double t) {
  if (t <= 0.0) return a;
  if (t >= 1.0) return b;
  const float s = static_cast<float>(t);
  Pose out = a;
  for (size_t n = 0; n < out.local.size() && n < b.local.size(); ++n) {
    Transform& o = out.local[n];
    const Transform& x = b.local[n];
    o.rotation = glm::normalize(glm::slerp(o.rotation, x.rotation, s));
    o.translation = glm::mix(o.translation, x.translation, s);
    o.scale = glm::mix(o.scale, x.scale, s);
  }
  return out;
}

}  // namespace isoskin
