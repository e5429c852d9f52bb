#include "isoskin/io/frame_sink.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/io/obj_sequence_writer.h"
#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("isoskin_test_" + name + "_" +
                      std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<char> readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class T>
T at(const std::vector<char>& bytes, size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

TEST(Pc2Writer, WritesTheStandardHeaderAndSampleMajorFloats) {
  const Rig rig = makeArmRig();
  const fs::path out = freshDir("pc2") / "arm.pc2";
  auto sink = makeFrameSink(out.string(), rig);
  sink->begin(rig.vertexCount(), {10, 12, 14}, 30.0);
  for (int f : {10, 12, 14}) {
    std::vector<glm::vec3> p = rig.restPositions;
    p[1].x = static_cast<float>(f);
    sink->write(f, p);
  }
  EXPECT_FALSE(fs::exists(out)) << "visible before commit";
  sink->commit();
  const std::vector<char> b = readAll(out);
  ASSERT_EQ(b.size(), 32u + 3u * rig.vertexCount() * 12u);
  EXPECT_EQ(std::memcmp(b.data(), "POINTCACHE2\0", 12), 0);
  EXPECT_EQ(at<int32_t>(b, 12), 1);
  EXPECT_EQ(at<int32_t>(b, 16), static_cast<int32_t>(rig.vertexCount()));
  EXPECT_EQ(at<float>(b, 20), 10.0f);
  EXPECT_EQ(at<float>(b, 24), 2.0f);
  EXPECT_EQ(at<int32_t>(b, 28), 3);
  const size_t frame2 = 32 + 2 * rig.vertexCount() * 12;
  EXPECT_EQ(at<float>(b, frame2 + 12), 14.0f);  // vertex 1, x, of the third sample
  EXPECT_EQ(at<float>(b, frame2 + 8), rig.restPositions[0].z);
}

uint32_t beU32(const std::vector<char>& bytes, size_t offset) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i)
    v = (v << 8) | static_cast<unsigned char>(bytes[offset + i]);
  return v;
}

float beFloat(const std::vector<char>& bytes, size_t offset) {
  const uint32_t u = beU32(bytes, offset);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

TEST(MddWriter, WritesBigEndianCountsTimesAndFrameMajorFloats) {
  const Rig rig = makeArmRig();
  const fs::path out = freshDir("mdd") / "arm.MDD";
  auto sink = makeFrameSink(out.string(), rig);
  sink->begin(rig.vertexCount(), {3, 6}, 24.0);
  for (int f : {3, 6}) {
    std::vector<glm::vec3> p = rig.restPositions;
    p[2] = glm::vec3(static_cast<float>(f), -1.5f, 0.25f);
    sink->write(f, p);
  }
  EXPECT_FALSE(fs::exists(out)) << "visible before commit";
  sink->commit();
  const std::vector<char> b = readAll(out);
  const size_t n = rig.vertexCount();
  ASSERT_EQ(b.size(), 8u + 2u * 4u + 2u * n * 12u);
  EXPECT_EQ(beU32(b, 0), 2u);
  EXPECT_EQ(beU32(b, 4), n);
  EXPECT_FLOAT_EQ(beFloat(b, 8), 3.0f / 24.0f);  // seconds
  EXPECT_FLOAT_EQ(beFloat(b, 12), 6.0f / 24.0f);
  const size_t frame1 = 16 + n * 12;
  EXPECT_EQ(beFloat(b, frame1 + 2 * 12), 6.0f);
  EXPECT_EQ(beFloat(b, frame1 + 2 * 12 + 4), -1.5f);
  EXPECT_EQ(beFloat(b, frame1 + 2 * 12 + 8), 0.25f);
  EXPECT_EQ(beFloat(b, 16 + 4), rig.restPositions[0].y);
}

TEST(PointCache, BlenderAxesAreXMinusZY) {
  const Rig rig = makeArmRig();
  const fs::path out = freshDir("axes") / "arm.pc2";
  ExportOptions options;
  options.cacheAxes = CacheAxes::Blender;
  auto sink = makeFrameSink(out.string(), rig, options);
  std::vector<glm::vec3> p = rig.restPositions;
  p[0] = glm::vec3(1.0f, 2.0f, 3.0f);
  sink->begin(rig.vertexCount(), {0}, 30.0);
  sink->write(0, p);
  sink->commit();
  const std::vector<char> b = readAll(out);
  EXPECT_EQ(at<float>(b, 32), 1.0f);
  EXPECT_EQ(at<float>(b, 36), -3.0f);
  EXPECT_EQ(at<float>(b, 40), 2.0f);
  EXPECT_THROW(parseCacheAxes("z"), InputError);
}

TEST(Pc2Writer, AnUnfinishedExportLeavesNoFile) {
  const Rig rig = makeArmRig();
  const fs::path dir = freshDir("pc2_abort");
  {
    auto sink = makeFrameSink((dir / "arm.pc2").string(), rig);
    sink->begin(rig.vertexCount(), {0, 1}, 30.0);
    sink->write(0, rig.restPositions);
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporary file or a half file was left behind";
}

TEST(ObjSequenceWriter, OneCompleteObjPerFrame) {
  const Rig rig = makeArmRig();
  const fs::path dir = freshDir("obj");
  auto sink = makeFrameSink((dir / "arm_{frame}.obj").string(), rig);
  sink->begin(rig.vertexCount(), {0, 5}, 30.0);
  sink->write(0, rig.restPositions);
  sink->write(5, rig.restPositions);
  sink->commit();
  ASSERT_TRUE(fs::exists(dir / "arm_0000.obj"));
  ASSERT_TRUE(fs::exists(dir / "arm_0005.obj"));
  std::ifstream in(dir / "arm_0005.obj");
  size_t v = 0, f = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("f ", 0) == 0) ++f;
  }
  EXPECT_EQ(v, rig.vertexCount());
  EXPECT_EQ(f, rig.triangles.size());
  EXPECT_EQ(ObjSequenceWriter::fileName("a{frame}b{frame}", 12, 4), "a0012b0012");
}

TEST(FrameSink, RejectsUnknownOutputsAndMissingFolders) {
  const Rig rig = makeArmRig();
  EXPECT_THROW(makeFrameSink("out.fbx", rig), InputError);
  EXPECT_FALSE(isKnownOutput("out.fbx"));
  EXPECT_TRUE(isKnownOutput("out.PC2"));
  EXPECT_TRUE(isKnownOutput("f_{frame}.obj"));
  auto sink = makeFrameSink("/nonexistent-folder/x.pc2", rig);
  EXPECT_THROW(sink->begin(rig.vertexCount(), {0}, 30.0), InputError);
}

}  // namespace
}  // namespace isoskin
