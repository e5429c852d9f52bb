#include "isoskin/rig/gltf_file.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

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

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The GLB's BIN chunk (the second chunk), or "" when there is none.
std::string glbBinary(const std::string& bytes) {
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) return {};
  const size_t at = 20 + size_t{readLE32(bytes, 12)};
  if (at + 8 > bytes.size() || readLE32(bytes, at + 4) != 0x004E4942u) return {};  // "BIN\0"
  const size_t length = readLE32(bytes, at);
  return at + 8 + length <= bytes.size() ? bytes.substr(at + 8, length) : std::string();
}

std::string decodeBase64(const std::string& text) {
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  for (unsigned char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      continue;  // padding and line breaks
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFFu));
    }
  }
  return out;
}

std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

size_t componentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

size_t componentSize(int type) {
  switch (type) {
    case 5120:
    case 5121:
      return 1;
    case 5122:
    case 5123:
      return 2;
    case 5125:
    case 5126:
      return 4;
    default:
      return 0;
  }
}

template <class T>
float load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return static_cast<float>(v);
}

/// One component at `p` of glTF component type `type`, normalised when asked (spec 3.11).
float component(const char* p, int type, bool normalized) {
  switch (type) {
    case 5120:
      return normalized ? std::max(load<int8_t>(p) / 127.0f, -1.0f) : load<int8_t>(p);
    case 5121:
      return normalized ? load<uint8_t>(p) / 255.0f : load<uint8_t>(p);
    case 5122:
      return normalized ? std::max(load<int16_t>(p) / 32767.0f, -1.0f) : load<int16_t>(p);
    case 5123:
      return normalized ? load<uint16_t>(p) / 65535.0f : load<uint16_t>(p);
    case 5125:
      return load<uint32_t>(p);
    default:
      return load<float>(p);
  }
}

/// `count` elements of `n` components of `type` from buffer view `view` at `offset`.
std::vector<float> readElements(const GltfFile& f, const std::string& what, size_t view,
                                size_t offset, size_t count, size_t n, int type, bool normalized) {
  const json& views = jsonMember(f.doc, "bufferViews");
  if (!views.is_array() || view >= views.size())
    throw InputError(f.path, what + " names a buffer view that does not exist");
  const json& v = views[view];
  const size_t buffer =
      jsonMember(v, "buffer").is_number_unsigned() ? v["buffer"].get<size_t>() : ~size_t{0};
  if (buffer >= f.buffers.size()) throw InputError(f.path, what + ": its buffer does not exist");
  const size_t size = componentSize(type);
  if (size == 0) throw InputError(f.path, what + " has an unknown component type");
  const size_t elem = n * size;
  const size_t stride = jsonMember(v, "byteStride").is_number_unsigned()
                            ? std::max(v["byteStride"].get<size_t>(), elem)
                            : elem;
  const size_t start = v.value("byteOffset", size_t{0}) + offset;
  const size_t length = v.value("byteLength", size_t{0});
  const std::string& bytes = f.buffers[buffer];
  if (count > 0 && (offset + (count - 1) * stride + elem > length ||
                    start + (count - 1) * stride + elem > bytes.size()))
    throw InputError(f.path, what + " reads past the end of its buffer");
  std::vector<float> out(count * n);
  for (size_t i = 0; i < count; ++i)
    for (size_t c = 0; c < n; ++c)
      out[i * n + c] = component(bytes.data() + start + i * stride + c * size, type, normalized);
  return out;
}

}  // namespace

const json& jsonMember(const json& object, const char* key) {
  static const json none;
  return object.is_object() && object.contains(key) ? object[key] : none;
}

std::string gltfJsonText(const std::string& path, const std::string& bytes) {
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

GltfFile readGltfFile(const std::string& path) {
  GltfFile f;
  f.path = path;
  const std::string bytes = readBytes(path);
  f.doc = json::parse(gltfJsonText(path, bytes), nullptr, false);
  if (f.doc.is_discarded() || !f.doc.is_object())
    throw InputError(path, "cannot read the file: its glTF JSON is malformed or truncated");
  const json& buffers = jsonMember(f.doc, "buffers");
  if (!buffers.is_array()) return f;
  for (size_t b = 0; b < buffers.size(); ++b) {
    const json& uri = jsonMember(buffers[b], "uri");
    std::string data;
    if (!uri.is_string()) {
      data = glbBinary(bytes);
    } else if (uri.get<std::string>().rfind("data:", 0) == 0) {
      const std::string& u = uri.get_ref<const std::string&>();
      data = decodeBase64(u.substr(u.find(',') + 1));
    } else {
      const auto file =
          std::filesystem::path(path).parent_path() / percentDecoded(uri.get<std::string>());
      std::error_code ec;
      if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(path,
                         "buffer " + std::to_string(b) + " names a missing file: " + file.string());
      data = readBytes(file.string());
    }
    if (data.size() < buffers[b].value("byteLength", size_t{0}))
      throw InputError(
          path, "buffer " + std::to_string(b) + " is shorter than its byteLength (truncated?)");
    f.buffers.push_back(std::move(data));
  }
  return f;
}

std::vector<float> readAccessor(const GltfFile& f, size_t index, size_t& components) {
  const std::string what = "accessor " + std::to_string(index);
  const json& accessors = jsonMember(f.doc, "accessors");
  if (!accessors.is_array() || index >= accessors.size())
    throw InputError(f.path, what + " does not exist");
  const json& a = accessors[index];
  components = componentCount(a.value("type", std::string()));
  const int type = a.value("componentType", 0);
  const size_t count = a.value("count", size_t{0});
  const bool normalized = a.value("normalized", false);
  if (components == 0) throw InputError(f.path, what + " has an unknown type");
  std::vector<float> out =
      jsonMember(a, "bufferView").is_number_unsigned()
          ? readElements(f, what, a["bufferView"].get<size_t>(), a.value("byteOffset", size_t{0}),
                         count, components, type, normalized)
          : std::vector<float>(count * components, 0.0f);
  const json& sparse = jsonMember(a, "sparse");
  if (sparse.is_object()) {
    const size_t n = sparse.value("count", size_t{0});
    const json& idx = jsonMember(sparse, "indices");
    const json& val = jsonMember(sparse, "values");
    const std::vector<float> at = readElements(
        f, what + " sparse indices", idx.value("bufferView", ~size_t{0}),
        idx.value("byteOffset", size_t{0}), n, 1, idx.value("componentType", 0), false);
    const std::vector<float> values =
        readElements(f, what + " sparse values", val.value("bufferView", ~size_t{0}),
                     val.value("byteOffset", size_t{0}), n, components, type, normalized);
    for (size_t i = 0; i < n; ++i) {
      const size_t e = static_cast<size_t>(at[i]);
      if (e >= count) throw InputError(f.path, what + " has a sparse index out of range");
      std::copy_n(values.begin() + static_cast<long>(i * components), components,
                  out.begin() + static_cast<long>(e * components));
    }
  }
  return out;
}

}  // namespace isoskin
