#include "isoskin/io/pc2_writer.h"

#include <cstdint>
#include <cstring>

#include "isoskin/base/error.h"

namespace isoskin {
namespace {

static_assert(sizeof(float) == 4, "PC2 stores float32");

template <class T>
void putLE(std::ostream& out, T value) {
  static_assert(sizeof(T) == 4, "PC2 fields are 4 bytes");
  unsigned char b[4];
  uint32_t u;
  std::memcpy(&u, &value, 4);
  for (int i = 0; i < 4; ++i)
    b[i] = static_cast<unsigned char>(u >> (8 * i));
  out.write(reinterpret_cast<const char*>(b), 4);
}

}  // namespace

void Pc2Writer::begin(size_t vertexCount, const std::vector<int>& frames, double /*fps*/) {
  if (frames.empty()) throw InputError(path_, "no frames to write");
  file_ = std::make_unique<AtomicFile>(path_);
  vertexCount_ = vertexCount;
  expected_ = frames.size();
  std::ostream& out = file_->stream();
  out.write("POINTCACHE2\0", 12);
  putLE(out, int32_t{1});
  putLE(out, static_cast<int32_t>(vertexCount));
  putLE(out, static_cast<float>(frames.front()));
  putLE(out, static_cast<float>(frames.size() > 1 ? frames[1] - frames[0] : 1));
  putLE(out, static_cast<int32_t>(frames.size()));
}

void Pc2Writer::write(int /*frame*/, const std::vector<glm::vec3>& positions) {
  if (positions.size() != vertexCount_) throw InputError(path_, "frame has the wrong vertex count");
  std::ostream& out = file_->stream();
  for (const glm::vec3& p : positions) {
    putLE(out, p.x);
    putLE(out, p.y);
    putLE(out, p.z);
  }
  ++written_;
}

void Pc2Writer::commit() {
  if (written_ != expected_) throw InputError(path_, "not every frame was written");
  file_->commit();
}

}  // namespace isoskin
