#include "isoskin/implicit/correction_report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/rig/default_rig.h"

namespace isoskin {
namespace {

// The arm's vertices with synthetic corrections: vertex v moves by v * 1e-3 along +x, its stop
// reason cycles through the six, iterations = v % 7, residual = v * 1e-4, confidence 1 on even
// vertices and 0.5 on odd ones.
CorrectionFrame syntheticFrame(const Rig& rig) {
  CorrectionFrame f;
  for (size_t v = 0; v < rig.vertexCount(); ++v) {
    Correction c;
    c.displacement = glm::vec3(1e-3f * float(v), 0.0f, 0.0f);
    c.magnitude = 1e-3f * float(v);
    c.iterations = static_cast<uint16_t>(v % 7);
    c.stop = static_cast<StopReason>(v % kStopReasonCount);
    c.residual = 1e-4f * float(v);
    c.confidence = v % 2 == 0 ? 1.0f : 0.5f;
    c.guarded = v % 5 == 0;
    f.corrections.push_back(c);
    f.base.push_back(rig.restPositions[v]);
    f.restIso.push_back(0.5);
  }
  return f;
}

TEST(CorrectionReport, SummaryCountsAndStatistics) {
  const Rig rig = makeArmRig();
  const CorrectionFrame f = syntheticFrame(rig);
  const size_t n = rig.vertexCount();  // 2594
  const CorrectionSummary s = summariseCorrections(f.corrections, rig.boundingDiagonal());
  EXPECT_EQ(s.vertices, n);
  EXPECT_EQ(s.moved, n - 1);  // vertex 0 does not move
  EXPECT_NEAR(s.maxMagnitude, 1e-3 * double(n - 1), 1e-6);
  EXPECT_NEAR(s.meanMagnitude, 1e-3 * double(n - 1) / 2.0, 1e-5);
  EXPECT_NEAR(s.medianMagnitude, 1e-3 * double(n / 2), 1e-6);
  EXPECT_EQ(s.maxIterations, 6);
  size_t total = 0;
  for (int r = 0; r < kStopReasonCount; ++r) {
    // 2594 = 6 * 432 + 2: the first two reasons get one more.
    EXPECT_EQ(s.stops[size_t(r)], r < 2 ? 433u : 432u) << stopReasonName(StopReason(r));
    total += s.stops[size_t(r)];
  }
  EXPECT_EQ(total, n);
  EXPECT_NEAR(s.meanConfidence, 0.75, 1e-9);
  EXPECT_EQ(s.partlyTrusted, n / 2);
  EXPECT_EQ(s.guarded, 519u);
  const std::string text = correctionSummaryText(rig, f, s, 3);
  EXPECT_NE(text.find("contact 433"), std::string::npos) << text;
  EXPECT_NE(text.find("below 1 at 1297 vertices"), std::string::npos) << text;
  EXPECT_NE(text.find("skin crossed skin: 519 vertices"), std::string::npos) << text;
  EXPECT_NE(text.find("2593 "), std::string::npos) << text;  // the most corrected vertex first
}

TEST(CorrectionReport, CsvAndJsonHoldOneRowPerVertex) {
  const Rig rig = makeArmRig();
  const CorrectionFrame f = syntheticFrame(rig);
  const CorrectionSummary s = summariseCorrections(f.corrections, rig.boundingDiagonal());
  const std::string path =
      (std::filesystem::temp_directory_path() / "isoskin_corrections_test.csv").string();
  writeCorrectionsCsv(path, rig, f);
  std::ifstream in(path);
  std::string header, line, last;
  std::getline(in, header);
  size_t rows = 0;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  std::filesystem::remove(path);
  EXPECT_EQ(rows, rig.vertexCount());
  EXPECT_EQ(header.rfind("vertex,welded,bone,rest_iso,", 0), 0u);
  // Vertex 2593 is the wrist-end centre (elbow's), moved 2.593 along x, stop 2593 % 6 = 1,
  // confidence 0.5 (odd), not guarded (2593 % 5 != 0).
  EXPECT_EQ(last.rfind("2593,", 0), 0u) << last;
  EXPECT_NE(last.find(",elbow,"), std::string::npos) << last;
  EXPECT_NE(last.find(",contact,"), std::string::npos) << last;
  EXPECT_NE(last.find(",0.5,0"), std::string::npos) << last;
  EXPECT_EQ(header.substr(header.rfind(",")), ",despiked");

  const nlohmann::json j = correctionsJson(rig, f, s, {{"model", "arm"}});
  EXPECT_EQ(j["model"], "arm");
  EXPECT_EQ(j["vertices"].size(), rig.vertexCount());
  EXPECT_EQ(j["stops"]["flat_gradient"], 432u);
  EXPECT_EQ(j["stops"]["low_confidence"], 432u);
  EXPECT_EQ(j["vertices"][11]["confidence"], 0.5);
  EXPECT_EQ(j["vertices"][10]["guarded"], true);
  EXPECT_EQ(j["summary"]["guarded"], 519u);  // 0, 5, .., 2590
  EXPECT_NEAR(j["vertices"][10]["final"][0].get<double>(), rig.restPositions[10].x + 0.01, 1e-6);
}

TEST(CorrectionReport, RefusesTablesOfAnotherSize) {
  const Rig rig = makeArmRig();
  CorrectionFrame f = syntheticFrame(rig);
  f.restIso.pop_back();
  EXPECT_THROW(writeCorrectionsCsv("/tmp/never_written.csv", rig, f), InputError);
  EXPECT_FALSE(std::filesystem::exists("/tmp/never_written.csv"));
}

}  // namespace
}  // namespace isoskin
