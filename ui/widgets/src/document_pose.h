#pragma once
// The pose a RigDocument shows at a frame: its clip at frame / fps and the extra joint rotations
// on top. Shared by the document (the frame shown) and the export job (every frame written), so
// that a file holds what the viewport shows.

#include <map>

#include <glm/glm.hpp>

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"

namespace isoskin::ui {

struct DocumentPose {
  int clip = -1;  // a clip of the rig; -1 or out of range: the rest pose
  double fps = 30.0;
  std::map<int, glm::vec3> rotations;  // joint -> degrees about its local x, y, z

  /// The pose of `frame` (seconds frame / fps into the clip), model frame.
  Pose at(const Rig& rig, int frame) const;
};

}  // namespace isoskin::ui
