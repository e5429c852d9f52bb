// Fit plus bake of every bone's field, per model and sampling mode (the fields issue's goal:
// poisson, mannequiny's 45 bones at resolution 64, under 3 s on 2 cores). `all` shows what the
// seed's every-vertex fit costs. Run: build/release/tests/bench/isoskin_fields_bench
// [--benchmark_filter=poisson]

#include <filesystem>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "isoskin/fields/field_bake.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/rig_import.h"

namespace {

using namespace isoskin;

void fitAndBake(benchmark::State& state, const Rig& rig, SamplingMode mode) {
  ImplicitSkinningParams params;
  params.sampling.mode = mode;
  size_t bones = 0, centres = 0, voxels = 0, largest = 0;
  double fit = 0.0, bake = 0.0;
  for (auto _ : state) {
    std::vector<std::string> warnings;
    const std::vector<BoneSamples> samples = selectSamples(rig, params.sampling, warnings);
    const BakedFields fields = bakeFields(rig, samples, params, noProgress());
    bones = fields.bones.size();
    centres = voxels = largest = 0;
    fit = bake = 0.0;
    for (const BoneField& f : fields.bones) {
      centres += f.info().samples;
      largest = std::max(largest, f.info().samples);
      voxels += f.info().activeVoxels;
      fit += f.info().fitSeconds;
      bake += f.info().bakeSeconds;
    }
  }
  state.counters["bones"] = static_cast<double>(bones);
  state.counters["centres"] = static_cast<double>(centres);
  state.counters["max_centres"] = static_cast<double>(largest);
  state.counters["voxels"] = static_cast<double>(voxels);
  // Summed over bones (thread time, not wall): where the time goes.
  state.counters["fit_s"] = fit;
  state.counters["bake_s"] = bake;
}

void registerRig(const std::string& name, std::shared_ptr<const Rig> rig, bool withAll) {
  benchmark::RegisterBenchmark(
      ("fields/poisson/" + name).c_str(),
      [rig](benchmark::State& s) { fitAndBake(s, *rig, SamplingMode::Poisson); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->MinTime(2.0);
  if (!withAll) return;
  benchmark::RegisterBenchmark(
      ("fields/all/" + name).c_str(),
      [rig](benchmark::State& s) { fitAndBake(s, *rig, SamplingMode::All); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1);
}

void registerModel(const std::string& name, const std::string& file) {
  const std::string path = std::string(ISOSKIN_MODELS_DIR) + "/" + file;
  if (!std::filesystem::exists(path)) return;
  ImportReport report;
  registerRig(name, std::make_shared<const Rig>(importRig(path, report)), true);
}

}  // namespace

int main(int argc, char** argv) {
  registerRig("default_arm", std::make_shared<const Rig>(makeArmRig()), true);
  registerModel("fox", "fox/Fox.glb");
  registerModel("cesium_man", "cesium_man/cesium_man.gltf");
  registerModel("mannequiny", "mannequiny/mannequiny.glb");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
