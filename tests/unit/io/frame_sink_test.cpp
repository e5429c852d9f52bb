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
  auto sink = makeFrameSink("/nonexistent-folder/x.pc2", rig);
  EXPECT_THROW(sink->begin(rig.vertexCount(), {0}, 30.0), InputError);
}

}  // namespace
}  // namespace isoskin
