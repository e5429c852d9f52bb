#include "isoskin/rig/gltf_preflight.h"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

#include <nlohmann/json.hpp>

#include "isoskin/base/error.h"
#include "isoskin/rig/gltf_file.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

uint32_t readLE32(const char* p) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

/// The JSON text of the file and, for a .glb, the length of its BIN chunk (buffer 0).
struct Container {
  std::string json;
  bool hasBin = false;
  uint64_t binLength = 0;
};

/// Reads a .gltf whole, or of a .glb its header, its JSON chunk and the BIN chunk's header
/// (the binary data itself is not read).
Container readContainer(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  char head[20];
  in.read(head, sizeof head);
  const std::streamsize got = in.gcount();
  Container c;
  if (got < 4 || std::memcmp(head, "glTF", 4) != 0) {
    in.clear();
    in.seekg(0);
    c.json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return c;
  }
  std::error_code ec;
  const uint64_t size = fs::file_size(path, ec);
  if (got < 20) throw InputError(path, "cannot read the file: truncated .glb (incomplete header)");
  if (readLE32(head + 4) != 2)
    throw InputError(path, "cannot read the file: not a glTF 2.0 binary (version " +
                               std::to_string(readLE32(head + 4)) + ")");
  const uint64_t length = readLE32(head + 12);
  if (readLE32(head + 16) != 0x4E4F534Au)  // "JSON"
    throw InputError(path, "cannot read the file: malformed .glb (the first chunk is not JSON)");
  if (20 + length > size)
    throw InputError(path, "cannot read the file: truncated .glb (the JSON chunk is cut off)");
  c.json.resize(length);
  in.read(c.json.data(), static_cast<std::streamsize>(length));
  char bin[8];
  if (20 + length + 8 <= size && in.read(bin, 8) && readLE32(bin + 4) == 0x004E4942u) {  // "BIN"
    c.hasBin = true;
    c.binLength = readLE32(bin);
    if (28 + length + c.binLength > size)
      throw InputError(path, "cannot read the file: truncated .glb (the BIN chunk is cut off)");
  }
  return c;
}

const json& member(const json& object, const char* key) {
  static const json none;
  return object.is_object() && object.contains(key) ? object[key] : none;
}

const json& array(const json& doc, const char* key) {
  static const json empty = json::array();
  const json& a = member(doc, key);
  return a.is_array() ? a : empty;
}

/// Reads glTF's "what N" for messages: "accessor 3".
std::string item(const char* what, size_t index) {
  return std::string(what) + " " + std::to_string(index);
}

/// A non-negative integer member (glTF indices, offsets, lengths, counts), or `fallback` when
/// it is absent; anything else is refused.
uint64_t integer(const std::string& path, const json& object, const char* key,
                 const std::string& owner, int64_t fallback = -1) {
  const json& v = member(object, key);
  if (v.is_null() && fallback >= 0) return static_cast<uint64_t>(fallback);
  if (!v.is_number_unsigned() || v.get<uint64_t>() > (uint64_t{1} << 53))
    throw InputError(path, owner + " has no valid '" + key + "' (a whole number >= 0)");
  return v.get<uint64_t>();
}

std::string shortUri(const std::string& uri) {
  return uri.size() <= 80 ? uri : uri.substr(0, 77) + "...";
}

std::string percentDecoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

/// Bytes a data: URI decodes to; refuses one that is not base64 or is over `limit`.
uint64_t dataUriBytes(const std::string& path, const std::string& uri, const std::string& owner,
                      uint64_t limit) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos ||
      uri.rfind(";base64", comma) + 7 != comma)
    throw InputError(path, owner + " has a data: URI that is not base64 (" + shortUri(uri) + ")");
  const std::string_view data(uri.data() + comma + 1, uri.size() - comma - 1);
  const size_t n = data.size();
  size_t pad = 0;
  while (pad < 2 && pad < n && data[n - 1 - pad] == '=')
    ++pad;
  for (size_t i = 0; i + pad < n; ++i) {
    const unsigned char ch = static_cast<unsigned char>(data[i]);
    if (!(std::isalnum(ch) || ch == '+' || ch == '/'))
      throw InputError(path, owner + " has a data: URI with bytes that are not base64");
  }
  if (n % 4 != 0) throw InputError(path, owner + " has a data: URI cut off (not whole base64)");
  const uint64_t bytes = n / 4 * 3 - pad;
  if (bytes > limit)
    throw InputError(path, owner + " embeds " + std::to_string(bytes >> 20) +
                               " MiB in a data: URI, over the limit of " +
                               std::to_string(limit >> 20) + " MiB");
  return bytes;
}

/// The bytes behind each buffer: checked URI, data present for the declared byteLength.
std::vector<uint64_t> checkBuffers(const std::string& path, const json& doc, const Container& c,
                                   uint64_t limit) {
  std::vector<uint64_t> lengths;
  const json& buffers = array(doc, "buffers");
  std::error_code cwd;
  const fs::path folder = fs::absolute(fs::path(path), cwd).parent_path();
  for (size_t b = 0; b < buffers.size(); ++b) {
    const std::string owner = item("buffer", b);
    const uint64_t declared = integer(path, buffers[b], "byteLength", owner);
    const json& uriValue = member(buffers[b], "uri");
    uint64_t available = 0;
    if (uriValue.is_null()) {
      if (b != 0 || !c.hasBin)
        throw InputError(path, owner + " has no URI and the file has no binary chunk");
      available = c.binLength;
    } else if (!uriValue.is_string()) {
      throw InputError(path, owner + " has a URI that is not a string");
    } else if (const std::string uri = uriValue.get<std::string>(); uri.rfind("data:", 0) == 0) {
      available = dataUriBytes(path, uri, owner, limit);
    } else {
      const std::string rel = percentDecoded(uri);
      const size_t colon = rel.find(':');
      const size_t slash = rel.find_first_of("/\\");
      const bool scheme =
          colon != std::string::npos && (slash == std::string::npos || colon < slash);
      bool up = false;
      for (size_t at = 0; at <= rel.size();) {
        const size_t end = std::min(rel.find_first_of("/\\", at), rel.size());
        up = up || rel.compare(at, end - at, "..") == 0;
        at = end + 1;
      }
      if (scheme || up || rel.empty() || rel[0] == '/' || rel[0] == '\\')
        throw InputError(path, owner + " has the URI '" + shortUri(uri) +
                                   "', which leaves the model's folder (only files beside the "
                                   "model or below it are read)");
      std::error_code ec;
      const fs::path file = fs::weakly_canonical(folder / rel, ec);
      const fs::path root = fs::weakly_canonical(folder, ec);
      const std::string fileText = file.string(), rootText = root.string() + "/";
      if (ec || fileText.compare(0, rootText.size(), rootText) != 0)
        throw InputError(path, owner + " has the URI '" + shortUri(uri) +
                                   "', which leads out of the model's folder (a link)");
      if (!fs::is_regular_file(file, ec))
        throw InputError(path, owner + " names the file '" + shortUri(uri) + "', which is missing");
      available = fs::file_size(file, ec);
    }
    if (declared > available)
      throw InputError(path, owner + " declares " + std::to_string(declared) +
                                 " bytes but holds only " + std::to_string(available));
    lengths.push_back(declared);
  }
  return lengths;
}

struct View {
  uint64_t length = 0;
  uint64_t stride = 0;  // 0: tightly packed
};

std::vector<View> checkViews(const std::string& path, const json& doc,
                             const std::vector<uint64_t>& buffers) {
  std::vector<View> views;
  const json& list = array(doc, "bufferViews");
  for (size_t v = 0; v < list.size(); ++v) {
    const std::string owner = item("buffer view", v);
    const uint64_t buffer = integer(path, list[v], "buffer", owner);
    const uint64_t offset = integer(path, list[v], "byteOffset", owner, 0);
    View view;
    view.length = integer(path, list[v], "byteLength", owner);
    view.stride = integer(path, list[v], "byteStride", owner, 0);
    if (buffer >= buffers.size()) throw InputError(path, owner + " names a missing buffer");
    if (offset + view.length > buffers[buffer])
      throw InputError(path, owner + " (bytes " + std::to_string(offset) + " to " +
                                 std::to_string(offset + view.length) + ") lies outside buffer " +
                                 std::to_string(buffer) + " (" + std::to_string(buffers[buffer]) +
                                 " bytes)");
    if (view.stride != 0 && (view.stride < 4 || view.stride > 252 || view.stride % 4 != 0))
      throw InputError(path, owner + " has a byteStride outside 4..252 in steps of 4");
    views.push_back(view);
  }
  return views;
}

/// Bytes of one element: components x component size, matrix columns padded to 4 bytes.
uint64_t elementBytes(const std::string& path, const json& accessor, const std::string& owner) {
  const uint64_t type = integer(path, accessor, "componentType", owner);
  const uint64_t size = type == 5120 || type == 5121   ? 1
                        : type == 5122 || type == 5123 ? 2
                        : type == 5125 || type == 5126 ? 4
                                                       : 0;
  if (size == 0) throw InputError(path, owner + " has an unknown componentType");
  const json& t = member(accessor, "type");
  const std::string name = t.is_string() ? t.get<std::string>() : "";
  static const std::pair<const char*, uint64_t> kinds[] = {
      {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 2}, {"MAT3", 3}, {"MAT4", 4}};
  for (const auto& [kind, n] : kinds)
    if (name == kind) return name.rfind("MAT", 0) == 0 ? n * ((n * size + 3) / 4 * 4) : n * size;
  throw InputError(path, owner + " has an unknown type '" + name + "'");
}

/// Refuses `count` elements of `bytes` each, `stride` apart, at `offset` in view `v`, unless
/// they fit in it.
void checkFits(const std::string& path, const std::vector<View>& views, uint64_t v, uint64_t offset,
               uint64_t count, uint64_t bytes, uint64_t stride, const std::string& owner) {
  if (v >= views.size()) throw InputError(path, owner + " names a missing buffer view");
  if (count > (uint64_t{1} << 32)) throw InputError(path, owner + " has a count over 2^32");
  const uint64_t step = stride != 0 ? stride : bytes;
  const uint64_t end = count == 0 ? offset : offset + step * (count - 1) + bytes;
  if (end > views[v].length)
    throw InputError(path, owner + " (" + std::to_string(count) + " elements, " +
                               std::to_string(end) + " bytes) does not fit in buffer view " +
                               std::to_string(v) + " (" + std::to_string(views[v].length) +
                               " bytes)");
}

void checkAccessors(const std::string& path, const json& doc, const std::vector<View>& views,
                    uint64_t limit) {
  const json& list = array(doc, "accessors");
  for (size_t a = 0; a < list.size(); ++a) {
    const std::string owner = item("accessor", a);
    const uint64_t bytes = elementBytes(path, list[a], owner);
    const uint64_t count = integer(path, list[a], "count", owner);
    const uint64_t offset = integer(path, list[a], "byteOffset", owner, 0);
    if (member(list[a], "bufferView").is_null()) {
      if (count > limit / bytes)
        throw InputError(path, owner + " is " + std::to_string(count) +
                                   " zeros without a buffer view, over the limit of " +
                                   std::to_string(limit >> 20) + " MiB");
    } else {
      const uint64_t v = integer(path, list[a], "bufferView", owner);
      checkFits(path, views, v, offset, count, bytes, v < views.size() ? views[v].stride : 0,
                owner);
    }
    const json& sparse = member(list[a], "sparse");
    if (sparse.is_null()) continue;
    const uint64_t n = integer(path, sparse, "count", owner + " sparse");
    if (n > count) throw InputError(path, owner + " has more sparse values than elements");
    const json& indices = member(sparse, "indices");
    const uint64_t indexType = integer(path, indices, "componentType", owner + " sparse indices");
    const uint64_t indexBytes = indexType == 5121   ? 1
                                : indexType == 5123 ? 2
                                : indexType == 5125 ? 4
                                                    : 0;
    if (indexBytes == 0) throw InputError(path, owner + " has sparse indices of an unknown type");
    checkFits(path, views, integer(path, indices, "bufferView", owner + " sparse indices"),
              integer(path, indices, "byteOffset", owner + " sparse indices", 0), n, indexBytes, 0,
              owner + " sparse indices");
    const json& values = member(sparse, "values");
    checkFits(path, views, integer(path, values, "bufferView", owner + " sparse values"),
              integer(path, values, "byteOffset", owner + " sparse values", 0), n, bytes, 0,
              owner + " sparse values");
  }
}

/// Images are not decoded; a data: URI image is still bounded (Assimp base64-decodes it).
void checkImages(const std::string& path, const json& doc, const std::vector<View>& views,
                 uint64_t limit) {
  const json& images = array(doc, "images");
  for (size_t i = 0; i < images.size(); ++i) {
    const json& uri = member(images[i], "uri");
    if (uri.is_string() && uri.get<std::string>().rfind("data:", 0) == 0)
      dataUriBytes(path, uri.get<std::string>(), item("image", i), limit);
    if (!member(images[i], "bufferView").is_null() &&
        integer(path, images[i], "bufferView", item("image", i)) >= views.size())
      throw InputError(path, item("image", i) + " names a missing buffer view");
  }
}

void checkSkinsAndWeights(const std::string& path, const json& doc) {
  const json& skins = array(doc, "skins");
  for (size_t s = 0; s < skins.size(); ++s)
    if (!member(skins[s], "inverseBindMatrices").is_number_integer())
      throw InputError(path, "skin " + std::to_string(s) +
                                 " has no inverseBindMatrices; Assimp 5.2, which isoskin reads "
                                 "glTF with, cannot import such a skin (export the matrices)");
  const json& accessors = array(doc, "accessors");
  const json& meshes = array(doc, "meshes");
  for (size_t m = 0; m < meshes.size(); ++m) {
    const json& prims = array(meshes[m], "primitives");
    for (size_t p = 0; p < prims.size(); ++p) {
      const json& attrs = member(prims[p], "attributes");
      if (!attrs.is_object()) continue;
      for (const auto& [name, index] : attrs.items()) {
        if (name.rfind("WEIGHTS_", 0) != 0 || !index.is_number_unsigned()) continue;
        const size_t a = index.get<size_t>();
        if (a >= accessors.size()) continue;  // Assimp reports it
        if (member(accessors[a], "componentType") != 5126)
          throw InputError(path, "mesh " + std::to_string(m) + " primitive " + std::to_string(p) +
                                     " stores " + name +
                                     " as normalised integers, which Assimp 5.2 misreads; "
                                     "export float weights");
      }
    }
  }
}

}  // namespace

void preflightGltf(const std::string& path, std::vector<std::string>& /*warnings*/,
                   uint64_t maxEmbeddedBytes) {
  const Container container = readContainer(path);
  const json doc = json::parse(container.json, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw InputError(path, "cannot read the file: its glTF JSON is malformed or truncated");
  const std::vector<uint64_t> buffers = checkBuffers(path, doc, container, maxEmbeddedBytes);
  const std::vector<View> views = checkViews(path, doc, buffers);
  checkAccessors(path, doc, views, maxEmbeddedBytes);
  checkImages(path, doc, views, maxEmbeddedBytes);
  checkSkinsAndWeights(path, doc);
}

}  // namespace isoskin
