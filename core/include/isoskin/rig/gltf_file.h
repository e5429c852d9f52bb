#pragma once
// A glTF 2.0 file read as it is, for what Assimp 5.2 loses (sampler modes, asset fields): the
// JSON document and its buffers, and accessors decoded to floats.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace isoskin {

struct GltfFile {
  std::string path;
  nlohmann::json doc;
  std::vector<std::string> buffers;  // bytes of each buffer: the GLB chunk, data URI or file
};

/// The JSON text of a .glb (its first chunk) or of a .gltf (the whole file `bytes`). Throws
/// InputError naming `path` for a truncated or malformed GLB container.
std::string gltfJsonText(const std::string& path, const std::string& bytes);

/// Reads the file, its JSON and every buffer. Throws InputError naming the file for a bad
/// container, malformed JSON, or a buffer that is missing or shorter than its byteLength.
GltfFile readGltfFile(const std::string& path);

/// Accessor `index` as count * components floats (normalised integers mapped to [0, 1] or
/// [-1, 1], other integers as they are), byteStride and sparse substitution applied; an
/// accessor without a bufferView reads as zeros. `components` is set from its type. Throws
/// InputError naming the file and the accessor for indices or ranges out of bounds.
std::vector<float> readAccessor(const GltfFile& file, size_t index, size_t& components);

/// `object[key]`, or a null value when `object` is not an object or lacks the key.
const nlohmann::json& jsonMember(const nlohmann::json& object, const char* key);

}  // namespace isoskin
