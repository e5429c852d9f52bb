#pragma once
// The deformer interface: a pose in, posed positions out. LBS and DQS implement it now; the
// implicit-skinning deformer slots in behind the same interface.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "isoskin/base/progress.h"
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
  /// Called with (i, positions of frames[i]) after each frame, in order.
  using FrameVisitor = std::function<void(size_t index, const std::vector<glm::vec3>& positions)>;
  /// deformFrame for each of `frames` in order, the same positions, handed to `visit` (which may
  /// throw to stop). A deformer with history hashes the sequence's poses once for all of them,
  /// where deformFrame does poses 0 .. frame on every call (to tell whether the sequence
  /// changed): exporting N frames costs N poses, not N^2 / 2; and it throws Cancelled between
  /// its sub-steps when `progress` asks for a stop (a far frame is a long track), reporting no
  /// percentage (those are the caller's).
  virtual void deformFrames(const std::vector<int>& frames, const PoseAtFrame& poseAt,
                            const FrameVisitor& visit, Progress& /*progress*/) {
    std::vector<glm::vec3> positions;
    for (size_t i = 0; i < frames.size(); ++i) {
      deformFrame(frames[i], poseAt, positions);
      visit(i, positions);
    }
  }
};

/// "lbs" or "dqs"; throws InputError for another name. The rig must outlive the deformer.
std::unique_ptr<Deformer> makeBaseDeformer(const Rig& rig, const std::string& method);

}  // namespace isoskin
