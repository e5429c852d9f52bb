#include "document_pose.h"

#include <glm/gtc/quaternion.hpp>

namespace isoskin::ui {

Pose DocumentPose::at(const Rig& rig, int frame) const {
  Pose pose =
      clip >= 0 && static_cast<size_t>(clip) < rig.clips.size()
          ? clipPose(rig, rig.clips[static_cast<size_t>(clip)], static_cast<float>(frame / fps))
          : restPose(rig);
  JointRotations extra;
  for (const auto& [joint, deg] : rotations)
    extra.emplace_back(joint, glm::quat(glm::radians(deg)));
  applyRotations(rig, extra, pose);
  return pose;
}

}  // namespace isoskin::ui
