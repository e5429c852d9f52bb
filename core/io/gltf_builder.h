#pragma once
// Assembles a glTF 2.0 asset: the JSON document and one binary buffer of aligned buffer views,
// written as .glb (JSON and BIN chunks) or .gltf (the buffer as a base64 data URI), through an
// AtomicFile. Private to io/.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "isoskin/io/atomic_file.h"

namespace isoskin {

class GltfBuilder {
 public:
  GltfBuilder();
  nlohmann::json& doc() { return doc_; }

  /// Appends `bytes` as a buffer view (4-byte aligned), with `target` (34962 vertex data,
  /// 34963 indices, 0 for none). Returns its index.
  size_t addView(const void* bytes, size_t size, int target = 0);
  /// A float accessor of `count` elements of `type` ("SCALAR", "VEC2", "VEC3", "VEC4", "MAT4")
  /// over `values` (count * components floats), with min and max when `bounds`.
  size_t addFloats(const std::vector<float>& values, const char* type, bool bounds, int target = 0);
  size_t addVec3(const std::vector<glm::vec3>& v, bool bounds, int target = 34962);
  /// A VEC3 accessor of `values` that stores only the non-zero elements (sparse, over an
  /// all-zero base) when they are fewer than half; dense otherwise. Min and max when `bounds`.
  size_t addDeltas(const std::vector<glm::vec3>& values, bool bounds);
  /// Unsigned indices (u16 when all fit, else u32), for triangles (target 34963).
  size_t addIndices(const std::vector<uint32_t>& indices);
  /// Unsigned-byte or unsigned-short integers (JOINTS_n), `type` VEC4.
  size_t addJoints(const std::vector<uint16_t>& joints, bool bytes);

  /// Writes the asset into `file` as .glb (`glb`) or .gltf and commits it. Returns the bytes.
  uint64_t write(AtomicFile& file, bool glb) const;

 private:
  size_t addAccessor(nlohmann::json accessor);
  nlohmann::json doc_;
  std::string bin_;
};

}  // namespace isoskin
