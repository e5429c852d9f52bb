#include "isoskin/io/point_cache_writer.h"

#include <cstdint>
#include <cstring>

#include "isoskin/base/error.h"

namespace isoskin {

static_assert(sizeof(float) == 4, "point caches store float32");

void PointCacheWriter::put(uint32_t bits) {
  unsigned char b[4];
  for (int i = 0; i < 4; ++i) {
    const int shift = format_ == Format::Pc2 ? 8 * i : 8 * (3 - i);  // PC2 LE, MDD BE
    b[i] = static_cast<unsigned char>(bits >> shift);
  }
  file_->stream().write(reinterpret_cast<const char*>(b), 4);
}

void PointCacheWriter::putFloat(float value) {
  uint32_t bits;
  std::memcpy(&bits, &value, 4);
  put(bits);
}

void PointCacheWriter::begin(size_t vertexCount, const std::vector<int>& frames, double fps) {
  if (frames.empty()) throw InputError(path_, "no frames to write");
  file_ = std::make_unique<AtomicFile>(path_);
  vertexCount_ = vertexCount;
  expected_ = frames.size();
  if (format_ == Format::Pc2) {
    file_->stream().write("POINTCACHE2\0", 12);
    put(1);
    put(static_cast<uint32_t>(vertexCount));
    putFloat(static_cast<float>(frames.front()));
    putFloat(static_cast<float>(frames.size() > 1 ? frames[1] - frames[0] : 1));
    put(static_cast<uint32_t>(frames.size()));
  } else {
    put(static_cast<uint32_t>(frames.size()));
    put(static_cast<uint32_t>(vertexCount));
    for (int f : frames)
      putFloat(static_cast<float>(f / fps));
  }
}

void PointCacheWriter::write(int /*frame*/, const std::vector<glm::vec3>& positions) {
  if (positions.size() != vertexCount_) throw InputError(path_, "frame has the wrong vertex count");
  for (const glm::vec3& p : positions) {
    const glm::vec3 c = toCacheAxes(axes_, p);
    putFloat(c.x);
    putFloat(c.y);
    putFloat(c.z);
  }
  ++written_;
}

void PointCacheWriter::commit() {
  if (written_ != expected_) throw InputError(path_, "not every frame was written");
  file_->commit();
}

}  // namespace isoskin
