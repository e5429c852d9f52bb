// The glTF preflight refuses, before Assimp allocates or reads anything, accessors and views
// that do not fit the data behind them, buffer URIs that leave the model's folder (naming the
// URI), and embedded data over the limit; sound files, files beside the model and external
// images pass.

#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "isoskin/base/error.h"
#include "isoskin/rig/gltf_preflight.h"
#include "scratch_dir.h"
#include "synthetic_gltf.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch() {
  const fs::path d = test::scratchDir("isoskin_gltf_preflight");
  fs::create_directories(d / "model");
  return d;
}

json soundDoc() {
  const std::string p = test::writeSyntheticGltf((scratch() / "sound.gltf").string(), {});
  std::ifstream in(p);
  return json::parse(in);
}

std::string write(const json& doc, const std::string& name = "model/edited.gltf") {
  const fs::path p = scratch() / name;
  std::ofstream(p) << doc.dump();
  return p.string();
}

/// The preflight's problem for the file, or "" when it passes.
std::string problem(const std::string& path, uint64_t limit = kGltfMaxEmbeddedBytes) {
  std::vector<std::string> warnings;
  try {
    preflightGltf(path, warnings, limit);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    return e.problem();
  }
  return "";
}

/// The synthetic file's one buffer, in bytes (the sizes below follow from it).
uint64_t bufferBytes(const json& doc) {
  return doc["buffers"][0]["byteLength"].get<uint64_t>();
}

std::string n(uint64_t v) {
  return std::to_string(v);
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(GltfPreflight, SoundFilePasses) {
  EXPECT_EQ(problem(write(soundDoc())), "");
}

TEST(GltfPreflight, AccessorLargerThanItsView) {
  json doc = soundDoc();
  doc["accessors"][0]["count"] = 1000000000;
  const std::string p = problem(write(doc));
  EXPECT_TRUE(has(p, "accessor 0 (1000000000 elements")) << p;
  const uint64_t view = doc["bufferViews"][0]["byteLength"].get<uint64_t>();
  EXPECT_TRUE(has(p, "does not fit in buffer view 0 (" + n(view) + " bytes)")) << p;
}

TEST(GltfPreflight, AccessorOffsetAndStride) {
  json doc = soundDoc();
  doc["accessors"][0]["byteOffset"] = 4;
  EXPECT_TRUE(has(problem(write(doc)), "does not fit in buffer view 0"));
  doc = soundDoc();
  doc["bufferViews"][0]["byteStride"] = 16;  // 3 VEC3 16 bytes apart need 44 bytes, not 36
  EXPECT_TRUE(has(problem(write(doc)), "does not fit in buffer view 0"));
  doc["bufferViews"][0]["byteStride"] = 6;
  EXPECT_TRUE(has(problem(write(doc)), "byteStride outside 4..252"));
}

TEST(GltfPreflight, ViewOutsideItsBuffer) {
  json doc = soundDoc();
  const uint64_t size = bufferBytes(doc);
  const size_t last = doc["bufferViews"].size() - 1;
  const uint64_t length = doc["bufferViews"][last]["byteLength"].get<uint64_t>();
  const uint64_t offset = size - length + 10;  // ends 10 bytes past the buffer
  doc["bufferViews"][last]["byteOffset"] = offset;
  const std::string p = problem(write(doc));
  EXPECT_TRUE(has(p, "buffer view " + n(last) + " (bytes " + n(offset) + " to " +
                         n(offset + length) + ") lies outside buffer 0 (" + n(size) + " bytes)"))
      << p;
}

TEST(GltfPreflight, BufferShorterThanDeclared) {
  json doc = soundDoc();
  const uint64_t size = bufferBytes(doc);
  doc["buffers"][0]["byteLength"] = 4096;
  EXPECT_TRUE(has(problem(write(doc)), "buffer 0 declares 4096 bytes but holds only " + n(size)));
}

TEST(GltfPreflight, BadNumbersAndKinds) {
  json doc = soundDoc();
  doc["accessors"][1]["count"] = -3;
  EXPECT_TRUE(has(problem(write(doc)), "accessor 1 has no valid 'count'"));
  doc = soundDoc();
  doc["accessors"][1]["componentType"] = 5130;
  EXPECT_TRUE(has(problem(write(doc)), "unknown componentType"));
  doc = soundDoc();
  doc["accessors"][1]["type"] = "VEC9";
  EXPECT_TRUE(has(problem(write(doc)), "unknown type 'VEC9'"));
  doc = soundDoc();
  doc["accessors"][1]["bufferView"] = 40;
  EXPECT_TRUE(has(problem(write(doc)), "names a missing buffer view"));
}

TEST(GltfPreflight, ZerosWithoutViewAreBounded) {
  json doc = soundDoc();
  doc["accessors"][1].erase("bufferView");
  doc["accessors"][1]["count"] = 4000000000u;
  EXPECT_TRUE(has(problem(write(doc)), "zeros without a buffer view, over the limit"));
}

TEST(GltfPreflight, UrisLeavingTheFolderAreRefusedByName) {
  for (const char* uri :
       {"../outside.bin", "sub/../../outside.bin", "%2e%2e/outside.bin", "/etc/passwd",
        "file:///etc/passwd", "http://example.com/a.bin", "https://example.com/a.bin",
        "ftp://example.com/a.bin", "C:\\models\\a.bin", "\\\\server\\share\\a.bin"}) {
    json doc = soundDoc();
    doc["buffers"][0]["uri"] = uri;
    const std::string p = problem(write(doc));
    EXPECT_TRUE(has(p, std::string("buffer 0 has the URI '") + uri + "'")) << uri << ": " << p;
    EXPECT_TRUE(has(p, "leaves the model's folder")) << p;
  }
}

TEST(GltfPreflight, FileBesideTheModelIsRead) {
  json doc = soundDoc();
  const std::string uri = doc["buffers"][0]["uri"].get<std::string>();
  const std::string encoded = uri.substr(uri.find(',') + 1);
  // Decode the synthetic buffer into a file beside the model, in a subfolder.
  std::string bytes;
  const std::string t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (size_t i = 0; i + 3 < encoded.size(); i += 4) {
    uint32_t n = 0;
    int pad = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = encoded[i + static_cast<size_t>(k)];
      n = n << 6 | (c == '=' ? (++pad, 0u) : static_cast<uint32_t>(t.find(c)));
    }
    for (int k = 0; k < 3 - pad; ++k)
      bytes += static_cast<char>(n >> (16 - 8 * k));
  }
  ASSERT_EQ(bytes.size(), bufferBytes(doc));
  fs::create_directories(scratch() / "model" / "data");
  std::ofstream(scratch() / "model" / "data" / "skin.bin", std::ios::binary) << bytes;
  doc["buffers"][0]["uri"] = "data/skin.bin";
  EXPECT_EQ(problem(write(doc)), "");
  doc["buffers"][0]["uri"] = "data/missing.bin";
  EXPECT_TRUE(has(problem(write(doc)), "names the file 'data/missing.bin', which is missing"));
  // A link inside the folder that points out of it.
  std::ofstream(scratch() / "outside.bin", std::ios::binary) << bytes;
  fs::remove(scratch() / "model" / "link.bin");
  fs::create_symlink(scratch() / "outside.bin", scratch() / "model" / "link.bin");
  doc["buffers"][0]["uri"] = "link.bin";
  EXPECT_TRUE(has(problem(write(doc)), "leads out of the model's folder"));
}

TEST(GltfPreflight, DataUrisAreBounded) {
  const json sound = soundDoc();
  const uint64_t size = bufferBytes(sound);
  const std::string path = write(sound);
  EXPECT_EQ(problem(path, size), "");
  EXPECT_TRUE(has(problem(path, size - 1), "buffer 0 embeds 0 MiB in a data: URI, over the limit"));
  json doc = soundDoc();
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAA*";
  EXPECT_TRUE(has(problem(write(doc)), "not base64"));
  doc["buffers"][0]["uri"] = "data:application/octet-stream,plain";
  EXPECT_TRUE(has(problem(write(doc)), "not base64"));
}

TEST(GltfPreflight, ImagesAreNotReadButEmbeddedOnesAreBounded) {
  json doc = soundDoc();
  doc["images"] = json::array({{{"uri", "../textures/skin.png"}}});  // never opened
  EXPECT_EQ(problem(write(doc)), "");
  // An image one and a half times the buffer, over a limit that the buffer meets.
  const uint64_t size = bufferBytes(doc);
  const size_t chars = 4 * ((3 * size / 2 + 2) / 3);
  doc["images"] = json::array({{{"uri", "data:image/png;base64," + std::string(chars, 'A')}}});
  EXPECT_TRUE(has(problem(write(doc), size), "image 0 embeds"));
}

/// A .glb of `doc` with `bin` as its BIN chunk, less its last `cut` bytes.
std::string writeGlb(const json& doc, const std::string& bin, size_t cut = 0) {
  std::string text = doc.dump();
  while (text.size() % 4 != 0)
    text += ' ';
  std::string out = "glTF";
  const auto le = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i)
      out += static_cast<char>(v >> (8 * i));
  };
  le(2);
  le(static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  le(static_cast<uint32_t>(text.size()));
  le(0x4E4F534Au);
  out += text;
  le(static_cast<uint32_t>(bin.size()));
  le(0x004E4942u);
  out += bin;
  out.resize(out.size() - cut);
  const fs::path p = scratch() / "model" / "edited.glb";
  std::ofstream(p, std::ios::binary) << out;
  return p.string();
}

TEST(GltfPreflight, GlbBinaryChunk) {
  json doc = soundDoc();
  const uint64_t size = bufferBytes(doc);
  doc["buffers"][0].erase("uri");
  EXPECT_EQ(problem(writeGlb(doc, std::string(size, '\0'))), "");
  EXPECT_TRUE(has(problem(writeGlb(doc, std::string(size - 72, '\0'))),
                  "buffer 0 declares " + n(size) + " bytes but holds only " + n(size - 72)));
  EXPECT_TRUE(has(problem(writeGlb(doc, std::string(size, '\0'), 10)), "BIN chunk is cut off"));
}

}  // namespace
}  // namespace isoskin
