#pragma once
// The deformer interface: a pose in, posed positions out. LBS and DQS implement it now; the
// implicit-skinning deformer slots in behind the same interface.

#include <memory>
#include <string>
#include <vector>

#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig.h"

namespace isoskin {

class Deformer {
 public:
  virtual ~Deformer() = default;
  virtual std::string name() const = 0;
  /// Posed positions in the model frame, one per rest position, in the file's order.
  virtual void deform(const Pose& pose, std::vector<glm::vec3>& out) = 0;
};

/// "lbs" or "dqs"; throws InputError for another name. The rig must outlive the deformer.
std::unique_ptr<Deformer> makeBaseDeformer(const Rig& rig, const std::string& method);

}  // namespace isoskin
