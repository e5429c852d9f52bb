// What the import sandbox costs: importRig in this process against loadRigIsolated (the
// isoskin-import worker: start, import, encode, pipe, decode, validate) on the largest shared
// models, and the encode/decode alone. Run:
// build/release/tests/bench/isoskin_import_bench

#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "isoskin/rig/import_sandbox.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/rig/rig_serial.h"

namespace {

using namespace isoskin;

std::string model(const char* relative) {
  return (std::filesystem::path(ISOSKIN_MODELS_DIR) / relative).string();
}

void inProcess(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    ImportReport report;
    benchmark::DoNotOptimize(importRig(path, report));
  }
}

void isolated(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    ImportReport report;
    benchmark::DoNotOptimize(loadRigIsolated(path, {}, report));
  }
}

void roundTrip(benchmark::State& state, const std::string& path) {
  ImportReport report;
  const Rig rig = importRig(path, report);
  size_t bytes = 0;
  for (auto _ : state) {
    Rig back;
    ImportReport backReport;
    const std::string encoded = encodeImport(rig, report);
    bytes = encoded.size();
    decodeImport(encoded, path, back, backReport);
  }
  state.counters["answer_bytes"] = static_cast<double>(bytes);
  state.counters["vertices"] = static_cast<double>(rig.vertexCount());
}

void registerModel(const char* name, const char* relative) {
  const std::string path = model(relative);
  if (!std::filesystem::exists(path)) return;
  benchmark::RegisterBenchmark((std::string("in_process/") + name).c_str(), inProcess, path)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark((std::string("isolated/") + name).c_str(), isolated, path)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark((std::string("encode_decode/") + name).c_str(), roundTrip, path)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  registerModel("quaternius_smooth_male", "quaternius_smooth_male/Smooth_Male_Casual.fbx");
  registerModel("mannequiny", "mannequiny/mannequiny.glb");
  registerModel("pab_arnaud", "pab_generic_man/arnaud.fbx");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
