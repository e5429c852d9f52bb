#pragma once
// One Wavefront OBJ per frame, named by a pattern with "{frame}". Every frame is written to a
// temporary file; commit() renames them all into place, so a failed or interrupted export
// leaves no frame behind, not even the complete ones.

#include <memory>
#include <string>
#include <vector>

#include "isoskin/io/atomic_file.h"
#include "isoskin/io/frame_sink.h"

namespace isoskin {

class ObjSequenceWriter : public FrameSink {
 public:
  ObjSequenceWriter(std::string pattern, const Rig& rig)
      : pattern_(std::move(pattern)), rig_(rig) {}
  void begin(size_t vertexCount, const std::vector<int>& frames, double fps) override;
  void write(int frame, const std::vector<glm::vec3>& positions) override;
  void commit() override;
  std::string describe() const override;

  /// The pattern with "{frame}" replaced by the frame number, zero-padded to `width` digits.
  static std::string fileName(const std::string& pattern, int frame, int width);

 private:
  std::string pattern_;
  const Rig& rig_;
  int width_ = 4;
  std::vector<int> frames_;
  std::vector<std::unique_ptr<AtomicFile>> files_;  // written and closed, not yet in place
};

}  // namespace isoskin
