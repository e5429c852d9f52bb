// LBS and DQS time per frame on the shared models (mannequiny is the goal's model) and on the
// default arm. Run: build/release/tests/bench/isoskin_bench [--benchmark_filter=mannequiny]

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "isoskin/default_rig.h"
#include "isoskin/pose.h"
#include "isoskin/rig_import.h"
#include "isoskin/skinning.h"

namespace {

using namespace isoskin;

void run(benchmark::State& state, const Rig& rig, bool dqs) {
  const AnimationClip* clip = rig.clips.empty() ? nullptr : &rig.clips.front();
  std::vector<glm::vec3> out;
  float t = 0.0f;
  for (auto _ : state) {
    // A new pose every frame, as in playback: the matrices are part of the frame's cost.
    const Pose pose = clip ? clipPose(rig, *clip, t) : restPose(rig);
    (dqs ? skinDqs : skinLbs)(rig, skinningMatrices(rig, pose), out);
    benchmark::DoNotOptimize(out.data());
    t = clip && t + 1.0f / 30.0f < clip->duration ? t + 1.0f / 30.0f : 0.0f;
  }
  state.counters["vertices"] = static_cast<double>(rig.vertexCount());
  state.counters["vertices/s"] = benchmark::Counter(
      static_cast<double>(rig.vertexCount()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void registerModel(const std::string& name, const std::string& file) {
  const std::string path = std::string(ISOSKIN_MODELS_DIR) + "/" + file;
  if (!std::filesystem::exists(path)) return;
  static std::vector<std::unique_ptr<Rig>> rigs;
  ImportReport report;
  rigs.push_back(std::make_unique<Rig>(importRig(path, report)));
  const Rig* rig = rigs.back().get();
  benchmark::RegisterBenchmark(("lbs/" + name).c_str(),
                               [rig](benchmark::State& s) { run(s, *rig, false); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("dqs/" + name).c_str(),
                               [rig](benchmark::State& s) { run(s, *rig, true); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

}  // namespace

int main(int argc, char** argv) {
  static const Rig arm = makeArmRig();
  benchmark::RegisterBenchmark("lbs/default_arm", [](benchmark::State& s) { run(s, arm, false); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("dqs/default_arm", [](benchmark::State& s) { run(s, arm, true); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  registerModel("mannequiny", "mannequiny/mannequiny.glb");
  registerModel("pab_arnaud", "pab_generic_man/arnaud.fbx");
  registerModel("cesium_man", "cesium_man/cesium_man.gltf");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
