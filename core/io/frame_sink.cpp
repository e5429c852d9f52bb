#include "isoskin/io/frame_sink.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "isoskin/base/error.h"
#include "isoskin/io/gltf_writer.h"
#include "isoskin/io/obj_sequence_writer.h"
#include "isoskin/io/point_cache_writer.h"

namespace isoskin {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

const char* const kOutputFormats =
    ".glb or .gltf (glTF 2.0), .pc2 (PC2 point cache), .mdd (MDD point cache) or a name with "
    "{frame} (one OBJ per frame)";

bool isKnownOutput(const std::string& path) {
  if (path.find("{frame}") != std::string::npos) return true;
  const std::string ext = lowerExtension(path);
  return ext == ".glb" || ext == ".gltf" || ext == ".pc2" || ext == ".mdd";
}

std::unique_ptr<FrameSink> makeFrameSink(const std::string& path, const Rig& rig,
                                         const ExportOptions& options) {
  if (path.find("{frame}") != std::string::npos)
    return std::make_unique<ObjSequenceWriter>(path, rig);
  const std::string ext = lowerExtension(path);
  if (ext == ".glb" || ext == ".gltf") return std::make_unique<GltfWriter>(path, rig, options);
  if (ext == ".pc2")
    return std::make_unique<PointCacheWriter>(path, PointCacheWriter::Format::Pc2,
                                              options.cacheAxes);
  if (ext == ".mdd")
    return std::make_unique<PointCacheWriter>(path, PointCacheWriter::Format::Mdd,
                                              options.cacheAxes);
  throw InputError(path, std::string("unknown output format: use ") + kOutputFormats);
}

std::string fileSizeNote(const std::string& path) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) return path + ": size unknown";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%ju bytes (%.2f MB)", static_cast<uintmax_t>(bytes),
                static_cast<double>(bytes) / 1e6);
  return path + ": " + buf;
}

}  // namespace isoskin
