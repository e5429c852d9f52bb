#include "gltf_builder.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace isoskin {
namespace {

using nlohmann::json;

size_t components(const char* type) {
  const std::string t = type;
  return t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : t == "VEC4" ? 4 : 16;
}

std::string base64(const std::string& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t n = uint32_t(static_cast<unsigned char>(in[i])) << 16;
    if (i + 1 < in.size()) n |= uint32_t(static_cast<unsigned char>(in[i + 1])) << 8;
    if (i + 2 < in.size()) n |= static_cast<unsigned char>(in[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? table[n & 63] : '=';
  }
  return out;
}

void putLE32(std::ostream& out, uint32_t v) {
  const char b[4] = {char(v & 0xFF), char((v >> 8) & 0xFF), char((v >> 16) & 0xFF),
                     char((v >> 24) & 0xFF)};
  out.write(b, 4);
}

}  // namespace

GltfBuilder::GltfBuilder() {
  doc_["asset"] = {{"version", "2.0"}, {"generator", "isoskin"}};
  doc_["bufferViews"] = json::array();
  doc_["accessors"] = json::array();
}

size_t GltfBuilder::addView(const void* bytes, size_t size, int target) {
  while (bin_.size() % 4 != 0)
    bin_.push_back('\0');
  json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", size}};
  if (target != 0) view["target"] = target;
  bin_.append(static_cast<const char*>(bytes), size);
  doc_["bufferViews"].push_back(view);
  return doc_["bufferViews"].size() - 1;
}

size_t GltfBuilder::addAccessor(json accessor) {
  doc_["accessors"].push_back(std::move(accessor));
  return doc_["accessors"].size() - 1;
}

size_t GltfBuilder::addFloats(const std::vector<float>& values, const char* type, bool bounds,
                              int target) {
  const size_t n = components(type);
  json a = {{"componentType", 5126}, {"count", values.size() / n}, {"type", type}};
  if (!values.empty()) a["bufferView"] = addView(values.data(), values.size() * 4, target);
  if (bounds) {
    std::vector<float> lo(n, std::numeric_limits<float>::max()), hi(n, -lo[0]);
    for (size_t i = 0; i < values.size(); ++i) {
      lo[i % n] = std::min(lo[i % n], values[i]);
      hi[i % n] = std::max(hi[i % n], values[i]);
    }
    if (values.empty()) lo = hi = std::vector<float>(n, 0.0f);
    a["min"] = lo;
    a["max"] = hi;
  }
  return addAccessor(std::move(a));
}

size_t GltfBuilder::addVec3(const std::vector<glm::vec3>& v, bool bounds, int target) {
  std::vector<float> flat(v.size() * 3);
  std::memcpy(flat.data(), v.data(), flat.size() * 4);
  return addFloats(flat, "VEC3", bounds, target);
}

size_t GltfBuilder::addDeltas(const std::vector<glm::vec3>& values, bool bounds) {
  std::vector<uint32_t> at;
  std::vector<float> nonZero;
  glm::vec3 lo(0.0f), hi(0.0f);  // the zeros count in the bounds
  for (size_t i = 0; i < values.size(); ++i) {
    const glm::vec3& d = values[i];
    lo = glm::min(lo, d);
    hi = glm::max(hi, d);
    if (d == glm::vec3(0.0f)) continue;
    at.push_back(static_cast<uint32_t>(i));
    nonZero.insert(nonZero.end(), {d.x, d.y, d.z});
  }
  if (2 * at.size() >= values.size()) return addVec3(values, bounds, 34962);
  json a = {{"componentType", 5126}, {"count", values.size()}, {"type", "VEC3"}};
  if (bounds) {
    a["min"] = {lo.x, lo.y, lo.z};
    a["max"] = {hi.x, hi.y, hi.z};
  }
  if (!at.empty()) {  // no bufferView and no sparse: all zeros
    a["sparse"] = {
        {"count", at.size()},
        {"indices", {{"bufferView", addView(at.data(), at.size() * 4)}, {"componentType", 5125}}},
        {"values", {{"bufferView", addView(nonZero.data(), nonZero.size() * 4)}}}};
  }
  return addAccessor(std::move(a));
}

size_t GltfBuilder::addIndices(const std::vector<uint32_t>& indices) {
  const uint32_t top = indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end());
  json a = {{"count", indices.size()}, {"type", "SCALAR"}};
  if (top < 65535) {
    std::vector<uint16_t> small(indices.begin(), indices.end());
    a["componentType"] = 5123;
    a["bufferView"] = addView(small.data(), small.size() * 2, 34963);
  } else {
    a["componentType"] = 5125;
    a["bufferView"] = addView(indices.data(), indices.size() * 4, 34963);
  }
  return addAccessor(std::move(a));
}

size_t GltfBuilder::addJoints(const std::vector<uint16_t>& joints, bool bytes) {
  json a = {{"count", joints.size() / 4}, {"type", "VEC4"}};
  if (bytes) {
    std::vector<uint8_t> small(joints.begin(), joints.end());
    a["componentType"] = 5121;
    a["bufferView"] = addView(small.data(), small.size(), 34962);
  } else {
    a["componentType"] = 5123;
    a["bufferView"] = addView(joints.data(), joints.size() * 2, 34962);
  }
  return addAccessor(std::move(a));
}

uint64_t GltfBuilder::write(AtomicFile& file, bool glb) const {
  json doc = doc_;
  json buffer = {{"byteLength", bin_.size()}};
  if (!glb) buffer["uri"] = "data:application/octet-stream;base64," + base64(bin_);
  if (!bin_.empty()) doc["buffers"] = json::array({buffer});
  std::string text = doc.dump();
  std::ostream& out = file.stream();
  uint64_t size = 0;
  if (glb) {
    while (text.size() % 4 != 0)
      text.push_back(' ');
    std::string bin = bin_;
    while (bin.size() % 4 != 0)
      bin.push_back('\0');
    size = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
    out.write("glTF", 4);
    putLE32(out, 2);
    putLE32(out, static_cast<uint32_t>(size));
    putLE32(out, static_cast<uint32_t>(text.size()));
    putLE32(out, 0x4E4F534Au);  // JSON
    out << text;
    if (!bin.empty()) {
      putLE32(out, static_cast<uint32_t>(bin.size()));
      putLE32(out, 0x004E4942u);  // BIN
      out.write(bin.data(), static_cast<std::streamsize>(bin.size()));
    }
  } else {
    out << text;
    size = text.size();
  }
  file.commit();
  return size;
}

}  // namespace isoskin
