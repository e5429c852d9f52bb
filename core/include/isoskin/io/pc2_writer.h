#pragma once
// PC2 point caches (the format of 3ds Max, Maya's and Blender's "Mesh Cache" modifiers):
// a 32-byte little-endian header "POINTCACHE2\0", version 1, point count, start frame, sample
// rate (frames between samples), sample count; then sample-major float32 x, y, z.

#include <memory>
#include <string>

#include "isoskin/io/atomic_file.h"
#include "isoskin/io/frame_sink.h"

namespace isoskin {

class Pc2Writer : public FrameSink {
 public:
  explicit Pc2Writer(std::string path) : path_(std::move(path)) {}
  void begin(size_t vertexCount, const std::vector<int>& frames, double fps) override;
  void write(int frame, const std::vector<glm::vec3>& positions) override;
  void commit() override;
  std::string describe() const override { return path_; }

 private:
  std::string path_;
  std::unique_ptr<AtomicFile> file_;
  size_t vertexCount_ = 0;
  size_t expected_ = 0;
  size_t written_ = 0;
};

}  // namespace isoskin
