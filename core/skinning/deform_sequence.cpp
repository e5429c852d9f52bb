#include "isoskin/skinning/deform_sequence.h"

#include "isoskin/base/error.h"

namespace isoskin {

void playFrames(const char* name, const std::vector<int>& frames, const PoseAtFrame& poseAt,
                Deformer& deformer, const Deformer::FrameVisitor& visit, Progress& progress) {
  progress.start(name);
  auto stop = [&](size_t done) {
    if (progress.wasInterrupted(static_cast<int>(100 * done / frames.size()))) throw Cancelled();
  };
  try {
    if (!frames.empty()) stop(0);
    deformer.deformFrames(
        frames, poseAt,
        [&](size_t i, const std::vector<glm::vec3>& positions) {
          visit(i, positions);
          if (i + 1 < frames.size()) stop(i + 1);
        },
        progress);
  } catch (const Cancelled&) {
    progress.end();
    throw;
  }
  progress.wasInterrupted(100);
}

void deformSequence(const std::vector<int>& frames, double fps, const PoseAtFrame& poseAt,
                    Deformer& deformer, FrameSink& sink, Progress& progress) {
  playFrames(("deform " + deformer.name()).c_str(), frames, poseAt, deformer,
             [&](size_t i, const std::vector<glm::vec3>& positions) {
               if (i == 0) sink.begin(positions.size(), frames, fps);
               sink.write(frames[i], positions);
             },
             progress);
  sink.commit();
  progress.end();
}

}  // namespace isoskin
