#pragma once
// One Wavefront OBJ per frame, named by a pattern with "{frame}". Each file is written to a
// temporary name and renamed when complete, so no frame is ever left half written.

#include <string>

#include "isoskin/io/frame_sink.h"

namespace isoskin {

class ObjSequenceWriter : public FrameSink {
 public:
  ObjSequenceWriter(std::string pattern, const Rig& rig)
      : pattern_(std::move(pattern)), rig_(rig) {}
  void begin(size_t vertexCount, const std::vector<int>& frames, double fps) override;
  void write(int frame, const std::vector<glm::vec3>& positions) override;
  void commit() override {}
  std::string describe() const override;

  /// The pattern with "{frame}" replaced by the frame number, zero-padded to `width` digits.
  static std::string fileName(const std::string& pattern, int frame, int width);

 private:
  std::string pattern_;
  const Rig& rig_;
  int width_ = 4;
  std::vector<int> frames_;
};

}  // namespace isoskin
