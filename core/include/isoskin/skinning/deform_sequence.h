#pragma once
// Deforms a sequence of frames into a FrameSink.

#include <functional>
#include <vector>

#include "isoskin/base/progress.h"
#include "isoskin/io/frame_sink.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {

/// The pose of a frame number.
using PoseAtFrame = std::function<Pose(int frame)>;

/// Poses each frame, deforms it and writes it, then commits the sink. Throws Cancelled when
/// progress asks to stop; the sink is then not committed and leaves no output behind.
void deformSequence(const std::vector<int>& frames, double fps, const PoseAtFrame& poseAt,
                    Deformer& deformer, FrameSink& sink, Progress& progress = noProgress());

}  // namespace isoskin
