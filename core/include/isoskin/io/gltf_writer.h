#pragma once
// glTF 2.0 export of deformed frames (.glb, or .gltf with the buffer embedded as a data URI).
//
// Both modes write the source mesh in the file's vertex order: one primitive per Rig::meshes
// entry with POSITION (the rest pose, model frame), NORMAL, TEXCOORD_0 and its material (base
// colour factor and texture) where the source has them, and one morph target per frame
// (POSITION and NORMAL deltas; sparse where most of a frame's deltas are zero, see
// GltfBuilder::addDeltas), played by a STEP weights animation that turns frame k's target fully
// on from half a frame before its time frame_k / fps (the first from 0) until half a frame
// before the next one's. Names (mesh, nodes, materials, clip, "frame NNNN" target names in
// mesh.extras.targetNames) and the source's copyright are carried over.
//
// Baked: no skin; the mesh node sits at the root with no transform, so playing the file gives
// each frame's positions, rest + delta_k (float rounding only).
// Skinned: the rig's nodes (rest TRS), its skin (joints, inverse bind matrices, every
// influence as JOINTS_n/WEIGHTS_n sets of 4) and a LINEAR joint animation keyed at the frame
// times with each frame's pose. Morph targets apply before skinning, so the target of frame k is
// the corrective delta in bind space, d = A^-1 (p - M b), with M = sum_j w_j S_j the vertex's
// blended skinning matrix (A its 3x3 part) and p the deformer's position; then
// M (b + d) = p. Where det A is below 1% of a rigid map of the same size (strong twists
// collapse LBS), d is large and the vertex and frame are counted in a warning; the largest
// |M (b + d) - p| over the clip, with d rounded to float, is reported in the notes.

#include <memory>
#include <string>
#include <vector>

#include "isoskin/io/atomic_file.h"
#include "isoskin/io/frame_sink.h"

namespace isoskin {

class GltfWriter : public FrameSink {
 public:
  /// The rig must outlive the writer. Skinned needs options.poseAt and a rig with joints
  /// (InputError naming the file otherwise).
  GltfWriter(std::string path, const Rig& rig, const ExportOptions& options);
  ~GltfWriter() override;
  void begin(size_t vertexCount, const std::vector<int>& frames, double fps) override;
  void write(int frame, const std::vector<glm::vec3>& positions) override;
  void commit() override;
  std::string describe() const override { return path_; }
  std::vector<std::string> notes() const override { return notes_; }
  std::vector<std::string> warnings() const override { return warnings_; }

  /// The largest |played position - deformer position| over the frames (model units), once
  /// committed.
  double maxReproductionError() const { return maxError_; }

 private:
  struct Frames;  // the frames' deltas and poses

  std::string path_;
  const Rig& rig_;
  ExportOptions options_;
  std::unique_ptr<Frames> frames_;
  std::unique_ptr<AtomicFile> file_;  // opened by begin(): an unwritable folder fails early
  std::vector<std::string> notes_, warnings_;
  double maxError_ = 0.0;
};

}  // namespace isoskin
