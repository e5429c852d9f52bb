#pragma once
// Where deformed frames go. Writers stream frames into temporary files and rename them into
// place on commit(), so an interrupted export never leaves a half-written output.

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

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
};

/// A PC2 point cache when `path` ends in .pc2; one OBJ per frame when it contains "{frame}"
/// (replaced by the zero-padded frame number, at least 4 digits). Throws InputError otherwise.
std::unique_ptr<FrameSink> makeFrameSink(const std::string& path, const Rig& rig);

}  // namespace isoskin
