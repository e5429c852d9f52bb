#include "isoskin/skinning/deform_sequence.h"

#include "isoskin/base/error.h"

namespace isoskin {

void deformSequence(const std::vector<int>& frames, double fps, const PoseAtFrame& poseAt,
                    Deformer& deformer, FrameSink& sink, Progress& progress) {
  progress.start(("deform " + deformer.name()).c_str());
  std::vector<glm::vec3> positions;
  bool begun = false;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (progress.wasInterrupted(static_cast<int>(100 * i / frames.size()))) {
      progress.end();
      throw Cancelled();
    }
    deformer.deformFrame(frames[i], poseAt, positions);
    if (!begun) {
      sink.begin(positions.size(), frames, fps);
      begun = true;
    }
    sink.write(frames[i], positions);
  }
  progress.wasInterrupted(100);
  sink.commit();
  progress.end();
}

}  // namespace isoskin
