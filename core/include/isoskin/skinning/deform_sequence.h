#pragma once
// Deforms a sequence of frames into a FrameSink.

#include <vector>

#include "isoskin/base/progress.h"
#include "isoskin/io/frame_sink.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {

/// Deforms each frame (Deformer::deformFrame) and writes it, then commits the sink. Throws
/// Cancelled when progress asks to stop; the sink is then not committed and leaves no output
/// behind.
void deformSequence(const std::vector<int>& frames, double fps, const PoseAtFrame& poseAt,
                    Deformer& deformer, FrameSink& sink, Progress& progress = noProgress());

}  // namespace isoskin
