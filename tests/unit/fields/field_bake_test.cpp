#include "isoskin/fields/field_bake.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "analytic_samples.h"
#include "isoskin/base/error.h"
#include "isoskin/fields/compact_support.h"
#include "isoskin/fields/field_bound.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/iso_surface.h"
#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

// The capsule of analytic_samples.h (axis z in [-2, 2], radius 1) fitted and baked in a frame
// whose origin is the capsule's bottom joint, like a bone from (0,0,-2) to (0,0,2).
struct CapsuleField {
  Hrbf hrbf;
  BoneFieldInfo info;
  BoneField field;
};

CapsuleField bakeCapsule(int resolution, double radius = 1.0) {
  const test::Samples s = test::capsuleSamples();
  CapsuleField c;
  c.hrbf = Hrbf::fit(s.points, s.normals, &c.info.fit);
  Bone bone;
  bone.start = glm::vec3(0, 0, -2);
  bone.end = glm::vec3(0, 0, 2);
  c.info.bone = "capsule";
  layoutField(s.points, boneRestFrame(bone), radius, resolution, c.info);
  c.field = bakeField(c.hrbf, c.info);
  return c;
}

// Deterministic points in the box [-2.5, 2.5]^2 x [-4.5, 4.5] around the capsule.
std::vector<glm::dvec3> probes(int n) {
  std::vector<glm::dvec3> out;
  uint32_t state = 987654321u;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1u << 24) * 2.0 - 1.0;
  };
  for (int i = 0; i < n; ++i)
    out.emplace_back(2.5 * next(), 2.5 * next(), 4.5 * next());
  return out;
}

struct GridError {
  double value = 0.0;     // max |f_grid - f|
  double gradient = 0.0;  // max |grad_grid - grad f| / max |grad f|
};

GridError gridError(CapsuleField& c) {
  FieldSampler sampler(c.field);
  GridError e;
  double gradScale = 0.0;
  double gradErr = 0.0;
  for (const glm::dvec3& p : probes(4000)) {
    // What the bake samples: the HRBF clipped to the bound (bone-local = model z + 2, no
    // rotation), through t_r.
    glm::dvec3 gradD, gradB;
    const double d = c.hrbf.valueAndGradient(p, gradD);
    const double db = boundedDistance(c.info.bound, p + glm::dvec3(0.0, 0.0, 2.0), d, gradD,
                                      0.1 * c.info.radius, gradB);
    FieldSample exact = compactField(db, gradB, c.info.radius);
    if (!c.field.inSupport(p)) exact = FieldSample{};  // f = 0 outside the box by definition
    const FieldSample got = sampler.sample(p);
    e.value = std::max(e.value, std::abs(got.value - exact.value));
    gradErr = std::max(gradErr, glm::length(got.gradient - exact.gradient));
    gradScale = std::max(gradScale, glm::length(exact.gradient));
  }
  e.gradient = gradErr / gradScale;
  return e;
}

TEST(FieldBake, SupportBoxIsTheBoundGrownByR) {
  const double r = 0.8, margin = 0.25 * r;  // field.bound_margin 0.25 by default
  const CapsuleField c = bakeCapsule(64, r);
  // Bone-local: origin at (0,0,-2), z along the bone, so local z = model z + 2.
  double zMin = 1e9, zMax = -1e9, radial = 0.0;
  for (const glm::dvec3& p : test::capsuleSamples().points) {
    zMin = std::min(zMin, p.z + 2.0);
    zMax = std::max(zMax, p.z + 2.0);
    radial = std::max(radial, std::hypot(p.x, p.y));
  }
  const FieldBound& b = c.info.bound;
  EXPECT_NEAR(b.z0, zMin, 1e-9);
  EXPECT_NEAR(b.z1, zMax, 1e-9);
  EXPECT_NEAR(b.radius, radial + margin, 1e-9);
  EXPECT_NEAR(b.boxMin.z, zMin - margin, 1e-9);
  // The samples' box grown by margin + r, within the capsule grown by r.
  EXPECT_NEAR(c.info.boxMin.z, zMin - margin - r, 1e-9);
  EXPECT_NEAR(c.info.boxMax.z, zMax + margin + r, 1e-9);
  EXPECT_NEAR(c.info.boxMax.x - c.info.boxMin.x, 2.0 * (radial + margin + r), 1e-2);
  EXPECT_NEAR(c.info.voxelSize, (zMax - zMin + 2.0 * (margin + r)) / 64, 1e-9);
}

TEST(FieldBake, FieldVanishesOnTheSupportBoxFaces) {
  // The grid ends where t_r has reached 0, so the field does not jump to the background there.
  const CapsuleField c = bakeCapsule(64, 0.8);
  const BoneFieldInfo& i = c.info;
  FieldSampler sampler(c.field);
  double worst = 0.0;
  for (int a = 0; a <= 20; ++a)
    for (int b = 0; b <= 20; ++b)
      for (int face = 0; face < 6; ++face) {
        glm::dvec3 t(a / 20.0, b / 20.0, face % 2);
        if (face / 2 == 1) t = glm::dvec3(t.z, t.x, t.y);
        if (face / 2 == 2) t = glm::dvec3(t.x, t.z, t.y);
        const glm::dvec3 local = i.boxMin + t * (i.boxMax - i.boxMin);
        const glm::dvec3 p(i.restFrame * glm::dvec4(local, 1.0));
        worst = std::max(worst, sampler.sample(p).value);
      }
  EXPECT_LT(worst, 1e-6);
}

TEST(FieldBake, GridAgreesWithTheAnalyticFieldAndConvergesWithResolution) {
  CapsuleField c32 = bakeCapsule(32), c64 = bakeCapsule(64), c128 = bakeCapsule(128);
  const GridError e32 = gridError(c32), e64 = gridError(c64), e128 = gridError(c128);
  std::printf(
      "grid vs analytic, max |f| error / max relative |grad f| error:\n"
      "  res 32: %.5f / %.4f\n  res 64: %.5f / %.4f\n  res 128: %.5f / %.4f\n",
      e32.value, e32.gradient, e64.value, e64.gradient, e128.value, e128.gradient);
  // At the default resolution the voxel is about 0.12 (an eighth of the capsule's radius).
  EXPECT_LT(e64.value, 1e-2);
  EXPECT_LT(e64.gradient, 0.05);
  // Trilinear interpolation is second order: the error shrinks by about 4 per halving.
  EXPECT_LT(e64.value, 0.5 * e32.value);
  EXPECT_LT(e128.value, 0.5 * e64.value);
  EXPECT_LT(e128.gradient, e64.gradient);
}

TEST(FieldBake, ConstantRegionsAreTilesOrBackground) {
  // With r = 0.25 the region f = 1 (d < -r) is about 12 voxels around the axis, so whole 8^3
  // leaves lie in it.
  const CapsuleField c = bakeCapsule(128, 0.25);
  const BoneFieldInfo& i = c.field.info();
  const glm::dvec3 dims = (i.boxMax - i.boxMin) / i.voxelSize + 1.0;
  const double boxVoxels = dims.x * dims.y * dims.z;
  std::printf("res 128, r 0.25: %zu voxels stored of %.0f in the box, %zu tiles, %.1f MB\n",
              i.activeVoxels, boxVoxels, i.activeTiles, i.memoryBytes / 1e6);
  EXPECT_GT(i.activeTiles, 0u);                        // the deep inside (f = 1) is tiled
  EXPECT_LT(double(i.activeVoxels), 0.8 * boxVoxels);  // the outside is background
}

TEST(FieldBake, CancelStopsTheBake) {
  const test::Samples s = test::capsuleSamples();
  const Hrbf hrbf = Hrbf::fit(s.points, s.normals);
  BoneFieldInfo info;
  Bone bone;
  bone.end = glm::vec3(0, 0, 1);
  layoutField(s.points, boneRestFrame(bone), 1.0, 64, info);
  std::atomic<int> slabs{0};
  const BoneField field = bakeField(hrbf, info, [&] { return ++slabs >= 3; });
  EXPECT_TRUE(field.empty());
  EXPECT_LT(slabs.load(), 20);
}

// Stops at the first poll past `stopAt` percent and records what it was shown.
class StoppingProgress : public Progress {
 public:
  explicit StoppingProgress(int stopAt) : stopAt_(stopAt) {}
  bool wasInterrupted(int percent) override {
    lastPercent = std::max(lastPercent, percent);
    ++polls;
    return percent >= stopAt_;
  }
  int lastPercent = -1;
  int polls = 0;

 private:
  int stopAt_;
};

TEST(FieldBake, BakingAllBonesReportsProgressAndCancels) {
  const Rig rig = makeArmRig();
  const ImplicitSkinningParams params;
  std::vector<std::string> warnings;
  const std::vector<BoneSamples> samples = selectSamples(rig, params.sampling, warnings);
  StoppingProgress all(101);
  EXPECT_EQ(bakeFields(rig, samples, params, all).bones.size(), 2u);
  EXPECT_EQ(all.lastPercent, 100);
  EXPECT_GT(all.polls, 10);
  StoppingProgress stop(30);
  EXPECT_THROW(bakeFields(rig, samples, params, stop), Cancelled);
  EXPECT_LT(stop.lastPercent, 100);
}

TEST(FieldIo, RoundTripIsExact) {
  const CapsuleField c = bakeCapsule(48);
  BakedFields fields;
  fields.model = "capsule model";
  fields.params.sampling.h = 0.1;
  fields.params.field.resolution = 48;
  fields.bones.push_back(c.field);
  const std::string path =
      (std::filesystem::temp_directory_path() / "isoskin_roundtrip_test.vdb").string();
  saveFields(path, fields);
  const BakedFields back = loadFields(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.bones.size(), 1u);
  EXPECT_EQ(back.model, fields.model);
  EXPECT_EQ(paramsToJson(back.params), paramsToJson(fields.params));
  const BoneFieldInfo& a = c.field.info();
  const BoneFieldInfo& b = back.bones[0].info();
  EXPECT_EQ(b.bone, a.bone);
  EXPECT_EQ(b.radius, a.radius);
  EXPECT_EQ(b.voxelSize, a.voxelSize);
  EXPECT_EQ(b.restFrame, a.restFrame);
  EXPECT_EQ(b.boxMin, a.boxMin);
  EXPECT_EQ(b.boxMax, a.boxMax);
  EXPECT_EQ(b.samples, a.samples);
  EXPECT_EQ(b.fit.maxValueResidual, a.fit.maxValueResidual);
  EXPECT_EQ(b.activeVoxels, a.activeVoxels);
  EXPECT_EQ(b.activeTiles, a.activeTiles);
  // Every sample bit-identical, inside and outside the box.
  FieldSampler sa(c.field), sb(back.bones[0]);
  for (const glm::dvec3& p : probes(3000)) {
    const FieldSample x = sa.sample(p), y = sb.sample(p);
    ASSERT_EQ(x.value, y.value);
    ASSERT_EQ(x.gradient, y.gradient);
  }
}

TEST(FieldIo, RefusesFilesItCannotUse) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  EXPECT_THROW(loadFields((dir / "isoskin_no_such_file.vdb").string()), InputError);
  const std::string empty = (dir / "isoskin_empty_test.vdb").string();
  { std::ofstream(empty, std::ios::binary); }
  EXPECT_THROW(loadFields(empty), InputError);
  const std::string junk = (dir / "isoskin_junk_test.vdb").string();
  { std::ofstream(junk, std::ios::binary) << "this is not a VDB file at all, just text"; }
  EXPECT_THROW(loadFields(junk), InputError);
  // A truncated real file.
  const CapsuleField c = bakeCapsule(32);
  BakedFields fields;
  fields.bones.push_back(c.field);
  const std::string whole = (dir / "isoskin_whole_test.vdb").string();
  saveFields(whole, fields);
  const auto size = std::filesystem::file_size(whole);
  std::filesystem::resize_file(whole, size / 2);
  try {
    loadFields(whole);
    ADD_FAILURE() << "a truncated file loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(whole), std::string::npos) << e.what();
  }
  for (const std::string& p : {empty, junk, whole})
    std::filesystem::remove(p);
}

TEST(FieldIo, AGridTypeOfAnyDeclaredLengthGivesAShortMessage) {
  // OpenVDB reads a grid's type as a string of the length the file declares and quotes it back
  // when the type is unknown: a corrupt length once printed megabytes of the file's bytes.
  const CapsuleField c = bakeCapsule(16);
  BakedFields fields;
  fields.bones.push_back(c.field);
  const std::string path =
      (std::filesystem::temp_directory_path() / "isoskin_long_type_test.vdb").string();
  saveFields(path, fields);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string type = "Tree_float_5_4_3";
  const size_t at = bytes.find(type);
  ASSERT_NE(at, std::string::npos);
  ASSERT_GE(at, 4u);
  // The declared length grows to 20 MB: the string runs over the rest of the file.
  const uint32_t length = 20u << 20;
  std::memcpy(&bytes[at - 4], &length, 4);
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes; }
  try {
    loadFields(path);
    ADD_FAILURE() << "a grid of a 20 MB type name loaded";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos);
    EXPECT_LT(message.size(), path.size() + 400) << message.substr(0, 400);
  }
  std::filesystem::remove(path);
}

TEST(FieldIo, EveryTruncationIsRefusedWithAShortMessage) {
  // At the end of a short file OpenVDB once took an unread string length (whatever the stack
  // held), so a cut at the wrong byte allocated and printed up to 4 GB: cut everywhere.
  const CapsuleField c = bakeCapsule(16);
  BakedFields fields;
  fields.bones.push_back(c.field);
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string whole = (dir / "isoskin_cut_source_test.vdb").string();
  const std::string cut = (dir / "isoskin_cut_test.vdb").string();
  saveFields(whole, fields);
  std::string bytes;
  {
    std::ifstream in(whole, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (size_t k = 1; k < 64; ++k) {
    const size_t size = bytes.size() * k / 64;
    { std::ofstream(cut, std::ios::binary | std::ios::trunc) << bytes.substr(0, size); }
    try {
      loadFields(cut);
      ADD_FAILURE() << "a file cut at " << size << " of " << bytes.size() << " bytes loaded";
    } catch (const InputError& e) {
      EXPECT_LT(std::string(e.what()).size(), cut.size() + 400) << size;
    }
  }
  std::filesystem::remove(whole);
  std::filesystem::remove(cut);
}

TEST(FieldIo, LibraryMessagesAreCutAndPrintable) {
  EXPECT_EQ(libraryMessage("short"), "short");
  EXPECT_EQ(libraryMessage("a\nb\x01"
                           "c"),
            "a?b?c");
  EXPECT_EQ(libraryMessage(std::string(1000, 'x').c_str(), 10), std::string(10, 'x') + "...");
}

// Signed volume of a closed mesh (positive when it faces outward) and its open-edge count.
double signedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const glm::uvec3& t : m.triangles)
    v += glm::dot(glm::dvec3(m.positions[t.x]),
                  glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z])));
  return v / 6.0;
}

size_t unpairedEdges(const TriangleMesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const glm::uvec3& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      ++directed[{t[k], t[(k + 1) % 3]}];
  size_t open = 0;
  for (const auto& [edge, count] : directed) {
    const auto twin = directed.find({edge.second, edge.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) ++open;
  }
  return open;
}

TEST(IsoSurface, CapsuleIsClosedOutwardAndNearTheCapsule) {
  const CapsuleField c = bakeCapsule(64);
  const TriangleMesh mesh = isoSurface(c.field);
  ASSERT_GT(mesh.triangles.size(), 500u);
  EXPECT_EQ(unpairedEdges(mesh), 0u);  // closed and consistently wound (each edge once each way)
  const double exactVolume = M_PI * 4.0 + 4.0 / 3.0 * M_PI;  // cylinder + the two half-spheres
  const double volume = signedVolume(mesh);
  double worst = 0.0;
  for (const glm::vec3& p : mesh.positions)
    worst = std::max(worst, std::abs(test::capsuleSdf(glm::dvec3(p))));
  std::printf("capsule iso-surface: %zu triangles, volume %.4f (exact %.4f), max |sdf| %.4f\n",
              mesh.triangles.size(), volume, exactVolume, worst);
  EXPECT_GT(volume, 0.0);  // outward
  EXPECT_NEAR(volume / exactVolume, 1.0, 0.03);
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace isoskin
