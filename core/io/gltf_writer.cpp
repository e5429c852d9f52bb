#include "isoskin/io/gltf_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "frame_normals.h"
#include "gltf_builder.h"
#include "gltf_skin.h"
#include "isoskin/base/error.h"

namespace isoskin {

using nlohmann::json;

struct GltfWriter::Frames {
  explicit Frames(const Rig& rig) : normals(rig) {}
  FrameNormals normals;
  std::vector<int> numbers;
  double fps = 30.0;
  std::vector<std::vector<glm::vec3>> dp, dn;  // per frame, per file vertex
  std::vector<Pose> poses;                     // skinned only
  std::unique_ptr<SkinCorrector> corrector;    // skinned only
  size_t nearSingular = 0;
  double maxError = 0.0;
};

namespace {

/// The materials, textures and images of the source, into the document; returns per
/// SourceSurface material its glTF material index.
std::vector<int> addMaterials(GltfBuilder& gltf, const SourceSurface& s, bool withUvs) {
  std::vector<int> index;
  json& doc = gltf.doc();
  for (const SourceMaterial& m : s.materials) {
    json pbr = {{"baseColorFactor", {m.baseColor.r, m.baseColor.g, m.baseColor.b, m.baseColor.a}},
                {"metallicFactor", m.metallic},
                {"roughnessFactor", m.roughness}};
    if (!m.image.empty() && withUvs) {
      doc["images"].push_back({{"bufferView", gltf.addView(m.image.data(), m.image.size())},
                               {"mimeType", m.imageMime}});
      doc["textures"].push_back({{"source", doc["images"].size() - 1}});
      pbr["baseColorTexture"] = {{"index", doc["textures"].size() - 1}};
    }
    json material = {{"pbrMetallicRoughness", pbr}};
    if (!m.name.empty()) material["name"] = m.name;
    if (m.doubleSided) material["doubleSided"] = true;
    doc["materials"].push_back(material);
    index.push_back(static_cast<int>(doc["materials"].size() - 1));
  }
  return index;
}

template <class T>
std::vector<T> slice(const std::vector<T>& all, const SourceMesh& m) {
  return {all.begin() + m.firstVertex, all.begin() + m.firstVertex + m.vertexCount};
}

std::string frameName(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame %04d", frame);
  return buf;
}

}  // namespace

GltfWriter::GltfWriter(std::string path, const Rig& rig, const ExportOptions& options)
    : path_(std::move(path)), rig_(rig), options_(options) {
  if (options_.gltf == GltfMode::Skinned && !options_.poseAt)
    throw InputError(path_, "a skinned glTF export needs the pose of each frame");
  if (options_.gltf == GltfMode::Skinned && rig_.joints.empty())
    throw InputError(path_, "the model has no joints to export a skinned glTF with");
}

GltfWriter::~GltfWriter() = default;

void GltfWriter::begin(size_t vertexCount, const std::vector<int>& frames, double fps) {
  if (vertexCount != rig_.vertexCount()) throw InputError(path_, "wrong vertex count");
  if (frames.empty()) throw InputError(path_, "no frames to write");
  file_ = std::make_unique<AtomicFile>(path_);
  frames_ = std::make_unique<Frames>(rig_);
  frames_->numbers = frames;
  frames_->fps = fps;
  if (options_.gltf == GltfMode::Skinned)
    frames_->corrector = std::make_unique<SkinCorrector>(rig_);
}

void GltfWriter::write(int frame, const std::vector<glm::vec3>& positions) {
  if (positions.size() != rig_.vertexCount())
    throw InputError(path_, "frame has the wrong vertex count");
  Frames& f = *frames_;
  const std::vector<glm::vec3> normals = f.normals.posed(positions);
  std::vector<glm::vec3> dp(positions.size()), dn(positions.size());
  if (f.corrector) {
    f.poses.push_back(options_.poseAt(frame));
    f.corrector->frame(f.poses.back(), positions, normals, f.normals.rest(), dp, dn, f.maxError,
                       f.nearSingular);
  } else {
    for (size_t v = 0; v < positions.size(); ++v) {
      dp[v] = positions[v] - rig_.restPositions[v];
      dn[v] = normals[v] - f.normals.rest()[v];
      const glm::dvec3 played = glm::dvec3(rig_.restPositions[v] + dp[v]);
      f.maxError = std::max(f.maxError, glm::length(played - glm::dvec3(positions[v])));
    }
  }
  f.dp.push_back(std::move(dp));
  f.dn.push_back(std::move(dn));
}

void GltfWriter::commit() {
  Frames& f = *frames_;
  const size_t n = f.numbers.size();
  if (f.dp.size() != n) throw InputError(path_, "not every frame was written");
  GltfBuilder gltf;
  json& doc = gltf.doc();
  if (!rig_.surface.copyright.empty()) doc["asset"]["copyright"] = rig_.surface.copyright;
  const SourceSurface& s = rig_.surface;
  const bool uvs = s.uvs.size() == rig_.vertexCount();
  const bool materials = s.meshMaterial.size() == rig_.meshes.size();
  const std::vector<int> material = materials ? addMaterials(gltf, s, uvs) : std::vector<int>();

  json primitives = json::array();
  for (size_t m = 0; m < rig_.meshes.size(); ++m) {
    const SourceMesh& sm = rig_.meshes[m];
    json attributes = {{"POSITION", gltf.addVec3(slice(rig_.restPositions, sm), true)},
                       {"NORMAL", gltf.addVec3(slice(f.normals.rest(), sm), false)}};
    if (uvs) {
      std::vector<float> flat;
      for (uint32_t v = sm.firstVertex; v < sm.firstVertex + sm.vertexCount; ++v)
        flat.insert(flat.end(), {s.uvs[v].x, s.uvs[v].y});
      attributes["TEXCOORD_0"] = gltf.addFloats(flat, "VEC2", false, 34962);
    }
    if (f.corrector) addSkinAttributes(gltf, rig_, sm, attributes);
    std::vector<uint32_t> indices;
    for (uint32_t t = sm.firstTriangle; t < sm.firstTriangle + sm.triangleCount; ++t)
      for (int c = 0; c < 3; ++c)
        indices.push_back(rig_.triangles[t][c] - sm.firstVertex);
    json targets = json::array();
    for (size_t k = 0; k < n; ++k)
      targets.push_back({{"POSITION", gltf.addDeltas(slice(f.dp[k], sm), true)},
                         {"NORMAL", gltf.addDeltas(slice(f.dn[k], sm), false)}});
    json primitive = {{"attributes", attributes},
                      {"indices", gltf.addIndices(indices)},
                      {"targets", targets},
                      {"extras", {{"name", sm.name}}}};
    if (materials && s.meshMaterial[m] >= 0)
      primitive["material"] = material[static_cast<size_t>(s.meshMaterial[m])];
    primitives.push_back(primitive);
  }
  std::vector<float> weights(n, 0.0f), times, switches, oneHot(n * n, 0.0f);
  weights[0] = 1.0f;
  json names = json::array();
  for (size_t k = 0; k < n; ++k) {
    times.push_back(static_cast<float>(f.numbers[k] / f.fps));
    // Frame k's target switches on half a frame before its time, so that a player sampling at
    // the frame's time (which float seconds cannot hold exactly) is never a frame behind.
    switches.push_back(static_cast<float>(std::max(0.0, (f.numbers[k] - 0.5) / f.fps)));
    oneHot[k * n + k] = 1.0f;
    names.push_back(frameName(f.numbers[k]));
  }
  const std::string name = rig_.name.empty() ? "isoskin" : rig_.name;
  doc["meshes"] = json::array({{{"name", name},
                                {"primitives", primitives},
                                {"weights", weights},
                                {"extras", {{"targetNames", names}}}}});
  json samplers = json::array(), channels = json::array();
  size_t meshNode = 0;
  if (f.corrector) {
    meshNode = addSkeleton(gltf, rig_, f.poses, times, samplers, channels);
  } else {
    doc["nodes"] = json::array({{{"name", name}, {"mesh", 0}}});
    doc["scenes"] = json::array({{{"nodes", {0}}}});
  }
  doc["scene"] = 0;
  samplers.push_back({{"input", gltf.addFloats(switches, "SCALAR", true)},
                      {"output", gltf.addFloats(oneHot, "SCALAR", false)},
                      {"interpolation", "STEP"}});
  channels.push_back(
      {{"sampler", samplers.size() - 1}, {"target", {{"node", meshNode}, {"path", "weights"}}}});
  doc["animations"] =
      json::array({{{"name", options_.clipName.empty() ? "rest pose" : options_.clipName},
                    {"samplers", samplers},
                    {"channels", channels}}});

  std::string ext = std::filesystem::path(path_).extension().string();
  for (char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  gltf.write(*file_, ext == ".glb");
  maxError_ = f.maxError;
  const double diagonal = std::max(1e-30, static_cast<double>(rig_.boundingDiagonal()));
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "glTF %s: %zu morph targets; largest reproduction error %.3g (%.3g of the "
                "diagonal)",
                f.corrector ? "skinned" : "baked", n, maxError_, maxError_ / diagonal);
  notes_ = {fileSizeNote(path_), buf};
  if (f.nearSingular > 0) {
    std::snprintf(buf, sizeof buf,
                  "%zu vertex-frames have a near-singular blended skinning matrix (strong "
                  "twists); their corrective deltas are large",
                  f.nearSingular);
    warnings_.push_back(path_ + ": " + buf);
  }
}

}  // namespace isoskin
