#pragma once
// Point caches: every vertex position of every frame, in the file's vertex order and the model
// frame (or the axes chosen by CacheAxes), as read by the "Mesh Cache" modifiers of Blender,
// Maya and 3ds Max, and by Houdini.
//
// PC2 (little-endian): a 32-byte header "POINTCACHE2\0", int32 version 1, int32 point count,
// float32 start frame, float32 sample rate (frames between samples), int32 sample count; then
// sample-major float32 x, y, z.
// MDD (big-endian): int32 frame count, int32 point count, float32 time of each frame (seconds),
// then frame-major float32 x, y, z.

#include <memory>
#include <string>

#include "isoskin/io/atomic_file.h"
#include "isoskin/io/cache_axes.h"
#include "isoskin/io/frame_sink.h"

namespace isoskin {

class PointCacheWriter : public FrameSink {
 public:
  enum class Format { Pc2, Mdd };
  PointCacheWriter(std::string path, Format format, CacheAxes axes = CacheAxes::Model)
      : path_(std::move(path)), format_(format), axes_(axes) {}
  void begin(size_t vertexCount, const std::vector<int>& frames, double fps) override;
  void write(int frame, const std::vector<glm::vec3>& positions) override;
  void commit() override;
  std::string describe() const override { return path_; }
  std::vector<std::string> notes() const override { return {fileSizeNote(path_)}; }

 private:
  void put(uint32_t bits);
  void putFloat(float value);

  std::string path_;
  Format format_;
  CacheAxes axes_;
  std::unique_ptr<AtomicFile> file_;
  size_t vertexCount_ = 0;
  size_t expected_ = 0;
  size_t written_ = 0;
};

}  // namespace isoskin
