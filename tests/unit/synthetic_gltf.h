#pragma once
// Writes tiny skinned glTF files for the importer's error paths: a triangle on one or two
// joints, with the defect a test asks for.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace isoskin::test {

struct SyntheticGltf {
  bool nanPosition = false;       // vertex 1's x is NaN
  bool noSkin = false;            // the mesh node has no skin and no JOINTS/WEIGHTS
  bool zeroWeightVertex = false;  // vertex 2's weights are all 0
  bool badJointNode = false;      // the skin names node 99, which does not exist
  bool noInverseBind = false;     // the skin has no inverseBindMatrices (valid glTF: identity)
  bool byteWeights = false;       // WEIGHTS_0 is normalised UNSIGNED_BYTE
  const char* interpolation = nullptr;  // adds a clip turning and moving "tip" (syntheticKeys)
};

/// The keys of the synthetic clip "turn" (times 0 and 1 s) on node "tip": rotation (x, y, z, w)
/// and translation. CUBICSPLINE adds the tangents of syntheticTangents(), in glTF's order
/// in-tangent, value, out-tangent per key.
inline const float* syntheticRotationKeys() {
  static const float q[8] = {0, 0, 0, 1, 0, 0, 0.7071068f, 0.7071068f};
  return q;
}
inline const float* syntheticTranslationKeys() {
  static const float t[6] = {0, 1, 0, 0.5f, 2, 0};
  return t;
}
/// Per key k = 0, 1: rotation in (4), rotation out (4), translation in (3), translation out (3).
inline const float* syntheticTangents(int k) {
  static const float a[2][14] = {{0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 3, 0, 0},
                                 {0, 0, 0.2f, 0, 0, 0, 0, 0, 0, -2, 0, 0, 0, 0}};
  return a[k];
}

inline std::string base64(const std::vector<uint8_t>& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t n = uint32_t(in[i]) << 16;
    if (i + 1 < in.size()) n |= uint32_t(in[i + 1]) << 8;
    if (i + 2 < in.size()) n |= in[i + 2];
    out += t[(n >> 18) & 63];
    out += t[(n >> 12) & 63];
    out += i + 1 < in.size() ? t[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? t[n & 63] : '=';
  }
  return out;
}

template <class T>
void append(std::vector<uint8_t>& b, T v) {
  uint8_t raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  b.insert(b.end(), raw, raw + sizeof(T));
}

/// Writes the file and returns its path.
inline std::string writeSyntheticGltf(const std::string& path, const SyntheticGltf& o) {
  std::vector<uint8_t> b;
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (int i = 0; i < 9; ++i)
    append(b, (o.nanPosition && i == 3) ? std::numeric_limits<float>::quiet_NaN() : pos[i]);
  for (uint16_t i : {0, 1, 2, 0})
    append(b, i);              // 3 indices + padding to 4 bytes: offset 36
  for (int v = 0; v < 3; ++v)  // JOINTS_0 u8 x4: offset 44
    for (uint8_t j : {uint8_t(0), uint8_t(1), uint8_t(0), uint8_t(0)})
      append(b, j);
  for (int v = 0; v < 3; ++v) {  // WEIGHTS_0 float x4: offset 56
    const bool zero = o.zeroWeightVertex && v == 2;
    for (float w : {zero ? 0.0f : 0.75f, zero ? 0.0f : 0.25f, 0.0f, 0.0f})
      append(b, w);
  }
  for (int j = 0; j < 2; ++j)  // inverse bind matrices: offset 104
    for (int k = 0; k < 16; ++k)
      append(b, (k % 5 == 0) ? 1.0f : (k == 13 && j == 1 ? -1.0f : 0.0f));
  for (float t : {0.0f, 1.0f})
    append(b, t);  // key times: offset 232
  const bool cubic = o.interpolation != nullptr && std::string(o.interpolation) == "CUBICSPLINE";
  for (int k = 0; k < 2; ++k) {  // rotation output: offset 240
    if (cubic)
      for (int c = 0; c < 4; ++c)
        append(b, syntheticTangents(k)[c]);
    for (int c = 0; c < 4; ++c)
      append(b, syntheticRotationKeys()[4 * k + c]);
    if (cubic)
      for (int c = 0; c < 4; ++c)
        append(b, syntheticTangents(k)[4 + c]);
  }
  const size_t translationAt = b.size();
  for (int k = 0; k < 2; ++k) {  // translation output
    if (cubic)
      for (int c = 0; c < 3; ++c)
        append(b, syntheticTangents(k)[8 + c]);
    for (int c = 0; c < 3; ++c)
      append(b, syntheticTranslationKeys()[3 * k + c]);
    if (cubic)
      for (int c = 0; c < 3; ++c)
        append(b, syntheticTangents(k)[11 + c]);
  }
  const size_t perKey = cubic ? 3 : 1;
  const std::string uri = "data:application/octet-stream;base64," + base64(b);
  std::string attrs = R"("POSITION": 0)";
  if (!o.noSkin) attrs += R"(, "JOINTS_0": 2, "WEIGHTS_0": 3)";
  const std::string skinRef = o.noSkin ? "" : R"(, "skin": 0)";
  const std::string ibm = o.noInverseBind ? "" : R"(, "inverseBindMatrices": 4)";
  const std::string weightType = o.byteWeights ? R"(5121, "normalized": true)" : "5126";
  const std::string anim =
      o.interpolation == nullptr
          ? ""
          : std::string(
                R"(, "animations": [{"name": "turn", "samplers": [{"input": 5, "output": 6, "interpolation": ")") +
                o.interpolation + R"("}, {"input": 5, "output": 7, "interpolation": ")" +
                o.interpolation +
                R"("}], "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}, )"
                R"({"sampler": 1, "target": {"node": 2, "path": "translation"}}]}])";
  const std::string json =
      std::string(R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"mesh": 0)") +
      skinRef + R"(}, {"name": "root", "children": [2]}, {"name": "tip", "translation": [0, 1, 0]}],
  "meshes": [{"primitives": [{"attributes": {)" +
      attrs + R"(}, "indices": 1}]}],
  "skins": [{"joints": [1, )" +
      (o.badJointNode ? "99" : "2") + R"(])" + ibm + R"(}],
  "buffers": [{"byteLength": )" +
      std::to_string(b.size()) + R"(, "uri": ")" + uri + R"("}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6},
    {"buffer": 0, "byteOffset": 44, "byteLength": 12},
    {"buffer": 0, "byteOffset": 56, "byteLength": 48},
    {"buffer": 0, "byteOffset": 104, "byteLength": 128},
    {"buffer": 0, "byteOffset": 232, "byteLength": 8},
    {"buffer": 0, "byteOffset": 240, "byteLength": )" +
      std::to_string(translationAt - 240) + R"(},
    {"buffer": 0, "byteOffset": )" +
      std::to_string(translationAt) + R"(, "byteLength": )" +
      std::to_string(b.size() - translationAt) + R"(}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5121, "count": 3, "type": "VEC4"},
    {"bufferView": 3, "componentType": )" +
      weightType + R"(, "count": 3, "type": "VEC4"},
    {"bufferView": 4, "componentType": 5126, "count": 2, "type": "MAT4"},
    {"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
    {"bufferView": 6, "componentType": 5126, "count": )" +
      std::to_string(2 * perKey) + R"(, "type": "VEC4"},
    {"bufferView": 7, "componentType": 5126, "count": )" +
      std::to_string(2 * perKey) + R"(, "type": "VEC3"}])" + anim + R"(
}
)";
  std::ofstream(path, std::ios::binary) << json;
  return path;
}

}  // namespace isoskin::test
