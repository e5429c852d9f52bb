#pragma once
// Deforms a sequence of frames into a FrameSink.

#include <vector>

#include "isoskin/base/progress.h"
#include "isoskin/io/frame_sink.h"
#include "isoskin/skinning/deformer.h"

namespace isoskin {

/// Deformer::deformFrames over `frames` under `progress`: started with `name`, given the share of
/// the frames done after each, 100 at the end. A stop it asks for (between frames, or inside
/// one: the deformer's sub-steps) throws Cancelled after progress.end(); otherwise ending it is
/// the caller's, after what it does with the frames.
void playFrames(const char* name, const std::vector<int>& frames, const PoseAtFrame& poseAt,
                Deformer& deformer, const Deformer::FrameVisitor& visit, Progress& progress);

/// Deforms each frame (Deformer::deformFrames, playFrames) and writes it, then commits the sink.
/// Throws Cancelled when progress asks to stop; the sink is then not committed and leaves no output
/// behind.
void deformSequence(const std::vector<int>& frames, double fps, const PoseAtFrame& poseAt,
                    Deformer& deformer, FrameSink& sink, Progress& progress = noProgress());

}  // namespace isoskin
