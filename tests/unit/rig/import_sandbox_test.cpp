// The import sandbox: the worker's rig equals the one read in-process, refusals keep their
// message, and a worker that aborts, crashes, allocates without end, spins or hangs becomes an
// InputError naming the file, as does a cancel. Real crashing inputs are in the CLI tests
// (tests/data/fuzz/sandbox); here stand-in workers (shell scripts) do each thing for sure.

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "isoskin/base/error.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/import_sandbox.h"
#include "isoskin/rig/rig_import.h"
#include "rig_compare.h"
#include "scratch_dir.h"
#include "test_models.h"

namespace isoskin {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  return test::scratchDir("isoskin_import_sandbox");
}

TEST(ImportSandbox, WorkerIsFound) {
  EXPECT_FALSE(importWorkerPath().empty());
}

// --import-seconds S (isoskin-cli and isoskin): S of CPU and 1.5 S of wall clock, so the
// defaults are what --import-seconds 120 sets.
TEST(ImportSandbox, SecondsSetCpuAndWallClock) {
  ImportLimits limits;
  limits.setSeconds(10.0);
  EXPECT_EQ(limits.cpuSeconds, 10.0);
  EXPECT_EQ(limits.wallSeconds, 15.0);
  limits.setSeconds(120.0);
  EXPECT_EQ(limits.wallSeconds, ImportLimits{}.wallSeconds);
  EXPECT_EQ(limits.cpuSeconds, ImportLimits{}.cpuSeconds);
}

TEST(ImportSandbox, SameRigAsInProcess) {
  ISOSKIN_REQUIRE_MODELS();
  const std::string model = test::modelPath("pab_generic_man/arnaud.fbx");
  const std::vector<std::string> anims{test::modelPath("pab_generic_man/locomotions.fbx")};
  ImportReport direct, isolated;
  const Rig a = loadRig(model, anims, direct);
  isolated.warnings.push_back("kept");
  const Rig b = loadRigIsolated(model, anims, isolated);
  test::expectSameRig(a, b);
  ASSERT_EQ(isolated.warnings.size(), direct.warnings.size() + 1);
  EXPECT_EQ(isolated.warnings.front(), "kept");
  EXPECT_EQ(isolated.renormalisedVertices, direct.renormalisedVertices);
  EXPECT_EQ(isolated.ignoredChannels, direct.ignoredChannels);
}

TEST(ImportSandbox, DefaultRigWithAnimationFile) {
  ISOSKIN_REQUIRE_MODELS();
  ImportReport report;
  try {
    loadRigIsolated("default", {test::modelPath("fox/Fox.glb")}, report);
    FAIL() << "bound the fox's clips to the arm";
  } catch (const InputError& e) {
    // The animation file is named, not the model.
    EXPECT_EQ(e.source(), test::modelPath("fox/Fox.glb"));
    EXPECT_NE(e.problem().find("no animation channel names a joint"), std::string::npos);
  }
}

TEST(ImportSandbox, RefusalKeepsItsMessage) {
  const std::string missing = (scratch() / "missing.glb").string();
  ImportReport report;
  try {
    loadRigIsolated(missing, {}, report);
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), missing);
    EXPECT_EQ(e.problem(), "no such file");
  }
}

// Fields read by the worker come back as loadFields reads them in-process, and its refusals
// keep their message.
TEST(ImportSandbox, FieldsComeBackAsReadInProcess) {
  ImplicitSkinningParams params;
  params.field.resolution = 12;
  const Rig rig = makeArmRig();
  const std::string path = (scratch() / "arm.vdb").string();
  saveFields(path, fitAndBakeFields(rig, params));
  const BakedFields direct = loadFields(path);
  const BakedFields isolated = loadFieldsIsolated(path);
  EXPECT_EQ(isolated.model, direct.model);
  EXPECT_EQ(paramsToJson(isolated.params), paramsToJson(direct.params));
  ASSERT_EQ(isolated.bones.size(), direct.bones.size());
  for (size_t b = 0; b < direct.bones.size(); ++b) {
    EXPECT_EQ(isolated.bones[b].info().bone, direct.bones[b].info().bone);
    EXPECT_EQ(isolated.bones[b].info().activeVoxels, direct.bones[b].info().activeVoxels);
    FieldSampler a(direct.bones[b]), c(isolated.bones[b]);
    for (const glm::vec3& p : rig.restPositions) {
      ASSERT_EQ(a.sample(glm::dvec3(p)).value, c.sample(glm::dvec3(p)).value);
      ASSERT_EQ(a.sample(glm::dvec3(p)).gradient, c.sample(glm::dvec3(p)).gradient);
    }
  }
  const std::string missing = (scratch() / "missing.vdb").string();
  try {
    loadFieldsIsolated(missing);
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), missing);
    EXPECT_EQ(e.problem(), "no such file");
  }
}

/// Runs loadRigIsolated on "model.glb" with a stand-in worker (a shell script) and returns the
/// error's problem; fails when there is none or it names another file.
std::string problemWith(const std::string& script, const ImportLimits& limits,
                        Progress& progress = noProgress()) {
  const fs::path worker =
      scratch() / ("worker_" + std::to_string(std::hash<std::string>{}(script)));
  {
    std::ofstream out(worker);
    out << "#!/bin/sh\n" << script << "\n";
  }
  fs::permissions(worker, fs::perms::owner_all);
  setenv("ISOSKIN_IMPORT_WORKER", worker.c_str(), 1);
  ImportReport report;
  std::string problem;
  try {
    loadRigIsolated("model.glb", {}, report, limits, progress);
    ADD_FAILURE() << "no error from: " << script;
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "model.glb");
    problem = e.problem();
  }
  unsetenv("ISOSKIN_IMPORT_WORKER");
  return problem;
}

bool has(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

TEST(ImportSandbox, AbortNamesTheAssertion) {
  const std::string p = problemWith(
      "echo 'ai_assert failure in ColladaLoader.cpp(1743): pos < size' >&2; kill -ABRT $$", {});
  EXPECT_TRUE(has(p, "aborted")) << p;
  EXPECT_TRUE(has(p, "ai_assert failure in ColladaLoader.cpp(1743)")) << p;
}

TEST(ImportSandbox, CrashIsAnError) {
  const std::string p = problemWith("kill -SEGV $$", {});
  EXPECT_TRUE(has(p, "crashed")) << p;
  EXPECT_TRUE(has(p, "signal 11")) << p;
}

TEST(ImportSandbox, RunawayAllocationStopsAtTheLimit) {
  ImportLimits limits;
  limits.memoryBytes = 64u << 20;
  const auto start = std::chrono::steady_clock::now();
  // tail keeps the whole of an endless line in memory.
  const std::string p = problemWith("exec tail /dev/zero", limits);
  EXPECT_TRUE(has(p, "more memory than the import limit of 64 MiB")) << p;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
}

TEST(ImportSandbox, OutOfMemoryExitIsTheMemoryLimit) {
  ImportLimits limits;
  limits.memoryBytes = 100u << 20;
  EXPECT_TRUE(has(problemWith("exit 3", limits), "more memory than the import limit of 100 MiB"));
}

TEST(ImportSandbox, HangStopsAtTheWallLimit) {
  ImportLimits limits;
  limits.wallSeconds = 0.3;
  const std::string p = problemWith("exec sleep 30", limits);
  EXPECT_TRUE(has(p, "longer than the import limit")) << p;
}

TEST(ImportSandbox, CpuLimitIsNamed) {
  const std::string p = problemWith("kill -XCPU $$", {});
  EXPECT_TRUE(has(p, "more CPU time than the import limit of 120 s")) << p;
}

TEST(ImportSandbox, GarbledAnswerIsRefused) {
  // A rig frame whose payload is not a rig.
  const std::string p = problemWith("printf 'R\\005\\0\\0\\0\\0\\0\\0\\0hello' >&3", {});
  EXPECT_TRUE(has(p, "answer is malformed")) << p;
}

TEST(ImportSandbox, CancelKillsTheWorker) {
  struct CancelSoon : Progress {
    int polls = 0;
    bool wasInterrupted(int) override { return ++polls > 5; }
  } cancel;
  const fs::path worker = scratch() / "sleeper";
  {
    std::ofstream out(worker);
    out << "#!/bin/sh\nexec sleep 30\n";
  }
  fs::permissions(worker, fs::perms::owner_all);
  setenv("ISOSKIN_IMPORT_WORKER", worker.c_str(), 1);
  ImportReport report;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(loadRigIsolated("model.glb", {}, report, {}, cancel), Cancelled);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  unsetenv("ISOSKIN_IMPORT_WORKER");
}

TEST(ImportSandbox, MissingWorkerIsSaid) {
  setenv("ISOSKIN_IMPORT_WORKER", (scratch() / "no_such_worker").c_str(), 1);
  ImportReport report;
  EXPECT_THROW(loadRigIsolated("model.glb", {}, report), std::runtime_error);
  unsetenv("ISOSKIN_IMPORT_WORKER");
}

}  // namespace
}  // namespace isoskin
