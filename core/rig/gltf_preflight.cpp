#include "isoskin/rig/gltf_preflight.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "isoskin/base/error.h"

namespace isoskin {
namespace {

using nlohmann::json;

uint32_t readLE32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<size_t>(i)]);
  return v;
}

/// The JSON text of a .glb (chunk 0) or of a .gltf (the whole file).
std::string jsonText(const std::string& path, const std::string& bytes) {
  if (bytes.size() < 4 || std::memcmp(bytes.data(), "glTF", 4) != 0) return bytes;
  if (bytes.size() < 20)
    throw InputError(path, "cannot read the file: truncated .glb (incomplete header)");
  if (readLE32(bytes, 4) != 2)
    throw InputError(path, "cannot read the file: not a glTF 2.0 binary (version " +
                               std::to_string(readLE32(bytes, 4)) + ")");
  const uint32_t length = readLE32(bytes, 12);
  if (readLE32(bytes, 16) != 0x4E4F534Au)  // "JSON"
    throw InputError(path, "cannot read the file: malformed .glb (the first chunk is not JSON)");
  if (20ull + length > bytes.size())
    throw InputError(path, "cannot read the file: truncated .glb (the JSON chunk is cut off)");
  return bytes.substr(20, length);
}

const json& member(const json& object, const char* key) {
  static const json none;
  return object.is_object() && object.contains(key) ? object[key] : none;
}

}  // namespace

void preflightGltf(const std::string& path, std::vector<std::string>& warnings) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const json doc = json::parse(jsonText(path, bytes), nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw InputError(path, "cannot read the file: its glTF JSON is malformed or truncated");

  const json& skins = member(doc, "skins");
  if (skins.is_array())
    for (size_t s = 0; s < skins.size(); ++s)
      if (!member(skins[s], "inverseBindMatrices").is_number_integer())
        throw InputError(path, "skin " + std::to_string(s) +
                                   " has no inverseBindMatrices; Assimp 5.2, which isoskin reads "
                                   "glTF with, cannot import such a skin (export the matrices)");

  const json& accessors = member(doc, "accessors");
  const json& meshes = member(doc, "meshes");
  if (meshes.is_array())
    for (size_t m = 0; m < meshes.size(); ++m) {
      const json& prims = member(meshes[m], "primitives");
      if (!prims.is_array()) continue;
      for (size_t p = 0; p < prims.size(); ++p) {
        const json& attrs = member(prims[p], "attributes");
        if (!attrs.is_object()) continue;
        for (const auto& [name, index] : attrs.items()) {
          if (name.rfind("WEIGHTS_", 0) != 0 || !index.is_number_unsigned()) continue;
          const size_t a = index.get<size_t>();
          if (!accessors.is_array() || a >= accessors.size()) continue;  // Assimp reports it
          if (member(accessors[a], "componentType") != 5126)
            throw InputError(path, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) +
                                       " stores " + name +
                                       " as normalised integers, which Assimp 5.2 misreads; "
                                       "export float weights");
        }
      }
    }

  const json& animations = member(doc, "animations");
  if (animations.is_array())
    for (size_t a = 0; a < animations.size(); ++a) {
      const json& samplers = member(animations[a], "samplers");
      if (!samplers.is_array()) continue;
      size_t nonLinear = 0;
      for (const json& s : samplers) {
        const json& mode = member(s, "interpolation");
        if (mode == "STEP" || mode == "CUBICSPLINE") ++nonLinear;
      }
      if (nonLinear == 0) continue;
      const json& name = member(animations[a], "name");
      warnings.push_back("clip '" +
                         (name.is_string() && !name.get<std::string>().empty()
                              ? name.get<std::string>()
                              : "animation_" + std::to_string(a)) +
                         "': " + std::to_string(nonLinear) +
                         " sampler(s) use STEP or CUBICSPLINE interpolation; Assimp 5.2 passes on "
                         "only the key values, so isoskin samples them linearly");
    }
}

}  // namespace isoskin
