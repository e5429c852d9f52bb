#include "isoskin/rig/rig_serial.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "isoskin/base/error.h"
#include "isoskin/rig/rest_mesh.h"

namespace isoskin {
namespace {

constexpr char kMagic[4] = {'I', 'S', 'K', 'R'};
constexpr uint32_t kVersion = 2;

static_assert(sizeof(glm::vec4) == 16 && sizeof(glm::vec2) == 8, "glm types are raw bytes");
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::uvec3) == 12 && sizeof(glm::quat) == 16 &&
                  sizeof(glm::mat4) == 64,
              "glm types are written as their raw bytes");

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "raw bytes only");
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    pod(static_cast<uint64_t>(v.size()));
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    pod(static_cast<uint64_t>(s.size()));
    out_.append(s);
  }
  void texts(const std::vector<std::string>& v) {
    pod(static_cast<uint64_t>(v.size()));
    for (const std::string& s : v)
      text(s);
  }
  template <class T>
  void track(const Track<T>& t) {
    array(t.times);
    array(t.values);
    pod(static_cast<uint8_t>(t.interpolation));
    array(t.inTangents);
    array(t.outTangents);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  template <class T>
  T pod() {
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  /// A count of items of `itemBytes` each (at least 1), refused when the bytes left cannot
  /// hold that many.
  size_t count(size_t itemBytes) {
    const uint64_t n = pod<uint64_t>();
    if (n > (bytes_.size() - at_) / itemBytes) fail("a count runs past the end");
    return static_cast<size_t>(n);
  }
  template <class T>
  void array(std::vector<T>& v) {
    const size_t n = count(sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
  }
  std::string text() {
    const size_t n = count(1);
    return std::string(take(n), n);
  }
  void texts(std::vector<std::string>& v) {
    v.resize(count(sizeof(uint64_t)));
    for (std::string& s : v)
      s = text();
  }
  template <class T>
  void track(Track<T>& t) {
    array(t.times);
    array(t.values);
    const uint8_t mode = pod<uint8_t>();
    if (mode > static_cast<uint8_t>(Interpolation::CubicSpline)) fail("an unknown interpolation");
    t.interpolation = static_cast<Interpolation>(mode);
    array(t.inTangents);
    array(t.outTangents);
    if (t.times.size() != t.values.size()) fail("a key track has times and values that differ");
    const size_t tangents = t.interpolation == Interpolation::CubicSpline ? t.times.size() : 0;
    if (t.inTangents.size() != tangents || t.outTangents.size() != tangents)
      fail("a key track has tangents that do not match its keys");
  }
  bool atEnd() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(source_, "the import worker's answer is malformed (" + why + ")");
  }

 private:
  const char* take(size_t n) {
    if (n > bytes_.size() - at_) fail("it is cut off");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  const std::string& bytes_;
  const std::string& source_;
  size_t at_ = 0;
};

}  // namespace

std::string encodeImport(const Rig& rig, const ImportReport& report) {
  Writer w;
  for (char c : kMagic)
    w.pod(c);
  w.pod(kVersion);
  w.text(rig.name);
  w.text(rig.sourcePath);
  w.array(rig.restPositions);
  w.array(rig.triangles);
  w.pod(static_cast<uint64_t>(rig.nodes.size()));
  for (const Node& n : rig.nodes) {
    w.text(n.name);
    w.pod(static_cast<int32_t>(n.parent));
    w.pod(n.restLocal);
  }
  w.pod(static_cast<uint64_t>(rig.joints.size()));
  for (const Joint& j : rig.joints) {
    w.text(j.name);
    w.pod(static_cast<int32_t>(j.node));
    w.pod(static_cast<int32_t>(j.parent));
    w.pod(j.inverseBind);
  }
  w.array(rig.weights.offsets);
  w.array(rig.weights.joints);
  w.array(rig.weights.weights);
  w.pod(static_cast<uint64_t>(rig.clips.size()));
  for (const AnimationClip& c : rig.clips) {
    w.text(c.name);
    w.pod(c.duration);
    w.pod(static_cast<uint64_t>(c.channels.size()));
    for (const NodeChannel& ch : c.channels) {
      w.pod(static_cast<int32_t>(ch.node));
      w.track(ch.translation);
      w.track(ch.rotation);
      w.track(ch.scale);
    }
  }
  w.pod(static_cast<uint64_t>(rig.meshes.size()));
  for (const SourceMesh& m : rig.meshes) {
    w.text(m.name);
    w.pod(m.firstVertex);
    w.pod(m.vertexCount);
    w.pod(m.firstTriangle);
    w.pod(m.triangleCount);
  }
  w.array(rig.welding.toWelded);
  w.pod(rig.welding.weldedCount);
  const SourceSurface& s = rig.surface;
  w.array(s.normals);
  w.array(s.uvs);
  w.array(s.meshMaterial);
  w.pod(static_cast<uint64_t>(s.materials.size()));
  for (const SourceMaterial& m : s.materials) {
    w.text(m.name);
    w.pod(m.baseColor);
    w.pod(m.metallic);
    w.pod(m.roughness);
    w.pod(static_cast<uint8_t>(m.doubleSided));
    w.text(m.image);
    w.text(m.imageMime);
  }
  w.text(s.copyright);

  w.texts(report.warnings);
  for (size_t v :
       {report.renormalisedVertices, report.maxInfluences, report.verticesOverFourInfluences,
        report.jointsWithoutVertices, report.skippedMeshes, report.ignoredChannels})
    w.pod(static_cast<uint64_t>(v));
  w.pod(report.lowestWeightSum);
  return w.take();
}

void decodeImport(const std::string& bytes, const std::string& source, Rig& rig,
                  ImportReport& report) {
  Reader r(bytes, source);
  for (char c : kMagic)
    if (r.pod<char>() != c) r.fail("no ISKR header");
  if (r.pod<uint32_t>() != kVersion) r.fail("another format version");
  Rig out;
  out.name = r.text();
  out.sourcePath = r.text();
  r.array(out.restPositions);
  r.array(out.triangles);
  out.nodes.resize(r.count(sizeof(uint64_t) + sizeof(int32_t) + sizeof(Transform)));
  for (Node& n : out.nodes) {
    n.name = r.text();
    n.parent = r.pod<int32_t>();
    n.restLocal = r.pod<Transform>();
  }
  out.joints.resize(r.count(sizeof(uint64_t) + 2 * sizeof(int32_t) + sizeof(glm::mat4)));
  for (Joint& j : out.joints) {
    j.name = r.text();
    j.node = r.pod<int32_t>();
    j.parent = r.pod<int32_t>();
    j.inverseBind = r.pod<glm::mat4>();
  }
  SparseWeights& w = out.weights;
  r.array(w.offsets);
  r.array(w.joints);
  r.array(w.weights);
  if (w.offsets.size() != out.restPositions.size() + 1 || w.offsets.front() != 0)
    r.fail("the weight rows do not match the vertices");
  for (size_t v = 0; v + 1 < w.offsets.size(); ++v)
    if (w.offsets[v + 1] < w.offsets[v]) r.fail("the weight rows are out of order");
  out.clips.resize(r.count(sizeof(uint64_t) + sizeof(float) + sizeof(uint64_t)));
  for (AnimationClip& c : out.clips) {
    c.name = r.text();
    c.duration = r.pod<float>();
    c.channels.resize(r.count(sizeof(int32_t) + 6 * sizeof(uint64_t)));
    for (NodeChannel& ch : c.channels) {
      ch.node = r.pod<int32_t>();
      r.track(ch.translation);
      r.track(ch.rotation);
      r.track(ch.scale);
    }
  }
  out.meshes.resize(r.count(sizeof(uint64_t) + 4 * sizeof(uint32_t)));
  for (SourceMesh& m : out.meshes) {
    m.name = r.text();
    m.firstVertex = r.pod<uint32_t>();
    m.vertexCount = r.pod<uint32_t>();
    m.firstTriangle = r.pod<uint32_t>();
    m.triangleCount = r.pod<uint32_t>();
    if (uint64_t{m.firstVertex} + m.vertexCount > out.restPositions.size() ||
        uint64_t{m.firstTriangle} + m.triangleCount > out.triangles.size())
      r.fail("a source mesh lies outside the merged mesh");
  }
  r.array(out.welding.toWelded);
  out.welding.weldedCount = r.pod<uint32_t>();
  if (out.welding.toWelded.size() != out.restPositions.size())
    r.fail("the welding does not match the vertices");
  for (uint32_t id : out.welding.toWelded)
    if (id >= out.welding.weldedCount) r.fail("the welding names a missing vertex");
  SourceSurface& s = out.surface;
  r.array(s.normals);
  r.array(s.uvs);
  r.array(s.meshMaterial);
  s.materials.resize(r.count(3 * sizeof(uint64_t) + sizeof(glm::vec4) + 2 * sizeof(float) + 1));
  for (SourceMaterial& m : s.materials) {
    m.name = r.text();
    m.baseColor = r.pod<glm::vec4>();
    m.metallic = r.pod<float>();
    m.roughness = r.pod<float>();
    m.doubleSided = r.pod<uint8_t>() != 0;
    m.image = r.text();
    m.imageMime = r.text();
  }
  s.copyright = r.text();
  const size_t n = out.restPositions.size();
  if ((!s.normals.empty() && s.normals.size() != n) || (!s.uvs.empty() && s.uvs.size() != n) ||
      (!s.meshMaterial.empty() && s.meshMaterial.size() != out.meshes.size()))
    r.fail("the source surface does not match the meshes");
  for (int m : s.meshMaterial)
    if (m < -1 || m >= static_cast<int>(s.materials.size()))
      r.fail("a mesh names a missing material");

  ImportReport rep;
  r.texts(rep.warnings);
  for (size_t* v : {&rep.renormalisedVertices, &rep.maxInfluences, &rep.verticesOverFourInfluences,
                    &rep.jointsWithoutVertices, &rep.skippedMeshes, &rep.ignoredChannels})
    *v = static_cast<size_t>(r.pod<uint64_t>());
  rep.lowestWeightSum = r.pod<float>();
  if (!r.atEnd()) r.fail("bytes follow the end");
  validateRig(out, source);
  out.mesh = std::make_shared<const RestMesh>(buildRestMesh(out));  // topology, as at import
  rig = std::move(out);
  report = std::move(rep);
}

}  // namespace isoskin
