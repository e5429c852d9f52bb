#pragma once
// The deformer interface: a pose in, posed positions out. LBS and DQS implement it now; the
// implicit-skinning deformer slots in behind the same interface.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

/// The pose of a frame number (a clip at frame / fps, and whatever the caller adds).
using PoseAtFrame = std::function<Pose(int frame)>;

class Deformer {
 public:
  virtual ~Deformer() = default;
  virtual std::string name() const = 0;
  /// Posed positions in the model frame, one per rest position, in the file's order.
  virtual void deform(const Pose& pose, std::vector<glm::vec3>& out) = 0;
  /// Frame `frame` of the sequence `poseAt`. A deformer with history (implicit skinning in
  /// tracking mode) follows the sequence's frames up to it; the others deform poseAt(frame).
  virtual void deformFrame(int frame, const PoseAtFrame& poseAt, std::vector<glm::vec3>& out) {
    deform(poseAt(frame), out);
  }
};

/// "lbs" or "dqs"; throws InputError for another name. The rig must outlive the deformer.
std::unique_ptr<Deformer> makeBaseDeformer(const Rig& rig, const std::string& method);

}  // namespace isoskin
