#include "isoskin/rig/gltf_preflight.h"

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "isoskin/base/error.h"
#include "isoskin/rig/gltf_file.h"

namespace isoskin {
using nlohmann::json;

void preflightGltf(const std::string& path, std::vector<std::string>& /*warnings*/) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const json doc = json::parse(gltfJsonText(path, bytes), nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw InputError(path, "cannot read the file: its glTF JSON is malformed or truncated");

  const json& skins = jsonMember(doc, "skins");
  if (skins.is_array())
    for (size_t s = 0; s < skins.size(); ++s)
      if (!jsonMember(skins[s], "inverseBindMatrices").is_number_integer())
        throw InputError(path, "skin " + std::to_string(s) +
                                   " has no inverseBindMatrices; Assimp 5.2, which isoskin reads "
                                   "glTF with, cannot import such a skin (export the matrices)");

  const json& accessors = jsonMember(doc, "accessors");
  const json& meshes = jsonMember(doc, "meshes");
  if (meshes.is_array())
    for (size_t m = 0; m < meshes.size(); ++m) {
      const json& prims = jsonMember(meshes[m], "primitives");
      if (!prims.is_array()) continue;
      for (size_t p = 0; p < prims.size(); ++p) {
        const json& attrs = jsonMember(prims[p], "attributes");
        if (!attrs.is_object()) continue;
        for (const auto& [name, index] : attrs.items()) {
          if (name.rfind("WEIGHTS_", 0) != 0 || !index.is_number_unsigned()) continue;
          const size_t a = index.get<size_t>();
          if (!accessors.is_array() || a >= accessors.size()) continue;  // Assimp reports it
          if (jsonMember(accessors[a], "componentType") != 5126)
            throw InputError(path, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) +
                                       " stores " + name +
                                       " as normalised integers, which Assimp 5.2 misreads; "
                                       "export float weights");
        }
      }
    }
}

}  // namespace isoskin
