#pragma once
// Where deformed frames go. Writers stream frames into temporary files and rename them into
// place on commit(), so an interrupted export never leaves a half-written output.
//
// A GUI or CLI export is:
//   ExportOptions o;  o.poseAt = poseAt;  o.clipName = clip.name;  (o.gltf = GltfMode::Skinned)
//   auto sink = makeFrameSink(path, rig, o);                       // refuses unknown formats
//   deformSequence(frames, fps, poseAt, deformer, *sink, progress);  // Cancelled: no file
//   sink->warnings(), sink->notes()                                // for the user

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/io/cache_axes.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Called once before the first frame with every frame number that will follow, in order.
  virtual void begin(size_t vertexCount, const std::vector<int>& frames, double fps) = 0;
  /// Positions in the model frame, in the file's vertex order.
  virtual void write(int frame, const std::vector<glm::vec3>& positions) = 0;
  /// Makes the outputs visible. Without it, the destructor discards them.
  virtual void commit() = 0;
  /// The files written (or to be written), for the user.
  virtual std::string describe() const = 0;
  /// After commit(): what the user should know (file size, reproduction error), one per line.
  virtual std::vector<std::string> notes() const { return {}; }
  /// After commit(): what went less well than it should (near-singular skinning matrices).
  virtual std::vector<std::string> warnings() const { return {}; }
};

/// glTF: the deformed frames as morph targets of the rest mesh without a skin (Baked), or the
/// source's skin and joint animation with the correction as corrective morph targets (Skinned).
enum class GltfMode { Baked, Skinned };

struct ExportOptions {
  GltfMode gltf = GltfMode::Baked;
  CacheAxes cacheAxes = CacheAxes::Model;  // PC2 and MDD
  /// The pose of each frame (the same function the deformer is driven with). Skinned glTF needs
  /// it: the corrective morph targets undo each frame's skinning.
  std::function<Pose(int frame)> poseAt;
  std::string clipName;  // names the glTF animation; empty: "rest pose"
};

/// The formats makeFrameSink writes, for messages.
extern const char* const kOutputFormats;

/// True when `path` names a format of makeFrameSink: .glb, .gltf, .pc2, .mdd (any letter case)
/// or a name with "{frame}" (one OBJ per frame).
bool isKnownOutput(const std::string& path);

/// The sink for `path`: glTF 2.0 binary or JSON (.glb, .gltf), a PC2 or MDD point cache (.pc2,
/// .mdd), or one OBJ per frame when it contains "{frame}" (replaced by the zero-padded frame
/// number, at least 4 digits). Throws InputError naming the formats for any other name, and
/// for a skinned glTF without options.poseAt or of a rig without joints.
std::unique_ptr<FrameSink> makeFrameSink(const std::string& path, const Rig& rig,
                                         const ExportOptions& options = {});

/// "N bytes (X MB)" of the file at `path`, for notes.
std::string fileSizeNote(const std::string& path);

}  // namespace isoskin
