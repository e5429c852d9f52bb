// LBS, DQS, Delta Mush and implicit-skinning time per frame, and the time to find a frame's
// crossing triangle pairs, on the shared models (mannequiny is the goal's model), on mannequiny
// subdivided once (subdivideRig: about 4x its welded vertices, to read how the cost grows with the
// mesh) and on the default arm. The implicit deformer's fields are baked once, outside the timing,
// the first time its benchmark runs. After the runs a table gives each model's ms/frame with the
// ratio to LBS, and the subdivided model's vertex and time ratios to the original (linear: time
// ratio <= 1.125 x vertex ratio, 4.5x for 4x). Run:
// build/release/tests/bench/isoskin_bench [--benchmark_filter=mannequiny]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"
#include "isoskin/rig/rig_import.h"
#include "isoskin/rig/subdivide.h"
#include "isoskin/skinning/delta_mush.h"
#include "isoskin/skinning/skinning.h"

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

// Delta Mush (LBS, then smoothing and the rest deltas): the same playback; the deformer (its rest
// smoothing) is made once, outside the timing.
void runDeltaMush(benchmark::State& state, const Rig& rig) {
  static std::map<const Rig*, std::unique_ptr<DeltaMushDeformer>> deformers;
  std::unique_ptr<DeltaMushDeformer>& d = deformers[&rig];
  if (!d) d = std::make_unique<DeltaMushDeformer>(rig);
  const AnimationClip* clip = rig.clips.empty() ? nullptr : &rig.clips.front();
  std::vector<glm::vec3> out;
  float t = 0.0f;
  for (auto _ : state) {
    const Pose pose = clip ? clipPose(rig, *clip, t) : restPose(rig);
    d->deform(pose, out);
    benchmark::DoNotOptimize(out.data());
    t = clip && t + 1.0f / 30.0f < clip->duration ? t + 1.0f / 30.0f : 0.0f;
  }
  state.counters["vertices"] = static_cast<double>(rig.vertexCount());
}

// The implicit deformer: the same playback, base skinning included; in tracking mode each frame
// follows the previous one (Deformer::deformFrame); after the last frame the clip goes on at
// frame 1, tracked from the cached state of frame 0 (frame 0 itself comes back from the cache
// without a correction, which would time nothing).
void runImplicit(benchmark::State& state, const Rig& rig, CorrectionMode mode) {
  static std::map<std::pair<const Rig*, CorrectionMode>, std::unique_ptr<ImplicitDeformer>>
      deformers;
  std::unique_ptr<ImplicitDeformer>& d = deformers[{&rig, mode}];
  if (!d) {
    ImplicitSkinningParams params;
    params.correction.mode = mode;
    d = std::make_unique<ImplicitDeformer>(rig, fitAndBakeFields(rig, params), params);
  }
  const AnimationClip* clip = rig.clips.empty() ? nullptr : &rig.clips.front();
  const PoseAtFrame poseAt = [&](int frame) {
    return clip ? clipPose(rig, *clip, static_cast<float>(frame / 30.0)) : restPose(rig);
  };
  const int frames = clip ? static_cast<int>(clip->duration * 30.0f) : 1;
  std::vector<glm::vec3> out;
  // Frame 0 once before the timing: in tracking mode it tracks from the bind pose, in sub-steps,
  // which is a jump's cost, not a frame's.
  d->deformFrame(0, poseAt, out);
  int frame = frames > 1 ? 1 : 0;
  size_t iterations = 0, vertices = 0;
  const size_t correctionsBefore = d->correctionCount();
  for (auto _ : state) {
    d->deformFrame(frame, poseAt, out);
    benchmark::DoNotOptimize(out.data());
    state.PauseTiming();
    for (const Correction& c : d->lastCorrections())
      iterations += c.iterations;
    vertices += out.size();
    state.ResumeTiming();
    frame = frame + 1 < frames ? frame + 1 : std::min(1, frames - 1);
  }
  state.counters["vertices"] = static_cast<double>(rig.vertexCount());
  state.counters["bones"] = static_cast<double>(d->fields().bones.size());
  state.counters["steps/vertex"] =
      vertices ? static_cast<double>(iterations) / static_cast<double>(vertices) : 0.0;
  // Tracking corrects once per sub-step and split step: its time over stateless's is mostly this.
  state.counters["corrections/frame"] =
      state.iterations() ? static_cast<double>(d->correctionCount() - correctionsBefore) /
                               static_cast<double>(state.iterations())
                         : 0.0;
}

// The crossing pairs of a DQS-skinned frame, as the quality metrics count them (a tree built over
// the posed triangles, every pair found): the test the fold relaxation makes of every corrected
// frame. The skinning is outside the timing.
void runCrossings(benchmark::State& state, const Rig& rig) {
  static std::map<const Rig*, std::unique_ptr<QualityRest>> rests;
  std::unique_ptr<QualityRest>& rest = rests[&rig];
  if (!rest) rest = std::make_unique<QualityRest>(makeQualityRest(rig));
  const AnimationClip* clip = rig.clips.empty() ? nullptr : &rig.clips.front();
  std::vector<glm::vec3> posed;
  float t = 0.0f;
  size_t pairs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    skinDqs(rig, skinningMatrices(rig, clip ? clipPose(rig, *clip, t) : restPose(rig)), posed);
    t = clip && t + 1.0f / 30.0f < clip->duration ? t + 1.0f / 30.0f : 0.0f;
    state.ResumeTiming();
    pairs += newIntersectingPairs(*rest, posed).size();
  }
  state.counters["triangles"] = static_cast<double>(rig.triangles.size());
  state.counters["pairs/frame"] =
      state.iterations() ? static_cast<double>(pairs) / static_cast<double>(state.iterations())
                         : 0.0;
}

// Whole passes over frames 1 .. the clip's last, at least 100 frames: every run times the same
// frames, so tracking's sub-steps per frame, and its ratio to stateless, do not depend on where
// the run stopped (stopped by time, the male's read 1.50 to 1.61 corrections a frame).
void registerImplicit(const std::string& name, const Rig* rig) {
  const AnimationClip* clip = rig->clips.empty() ? nullptr : &rig->clips.front();
  const int pass = clip ? std::max(1, static_cast<int>(clip->duration * 30.0f) - 1) : 1;
  const benchmark::IterationCount frames = pass * ((100 + pass - 1) / pass);
  for (const CorrectionMode mode : {CorrectionMode::Stateless, CorrectionMode::Tracking})
    benchmark::RegisterBenchmark(
        ((mode == CorrectionMode::Tracking ? "implicit-tracking/" : "implicit/") + name).c_str(),
        [rig, mode](benchmark::State& s) { runImplicit(s, *rig, mode); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(frames);
}

struct Model {
  std::string name;
  size_t vertices = 0, welded = 0;
};
std::vector<Model>& models() {
  static std::vector<Model> m;
  return m;
}

void registerRig(const std::string& name, const Rig* rig) {
  models().push_back({name, rig->vertexCount(), rig->welding.weldedCount});
  benchmark::RegisterBenchmark(("lbs/" + name).c_str(),
                               [rig](benchmark::State& s) { run(s, *rig, false); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("dqs/" + name).c_str(),
                               [rig](benchmark::State& s) { run(s, *rig, true); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark(("deltamush/" + name).c_str(),
                               [rig](benchmark::State& s) { runDeltaMush(s, *rig); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  registerImplicit(name, rig);
  benchmark::RegisterBenchmark(("crossings/" + name).c_str(),
                               [rig](benchmark::State& s) { runCrossings(s, *rig); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
}

/// The model, and with `subdivided` also its subdivideRig version as NAME_x4.
void registerModel(const std::string& name, const std::string& file, bool subdivided = false) {
  const std::string path = std::string(ISOSKIN_MODELS_DIR) + "/" + file;
  if (!std::filesystem::exists(path)) return;
  static std::vector<std::unique_ptr<Rig>> rigs;
  ImportReport report;
  rigs.push_back(std::make_unique<Rig>(importRig(path, report)));
  const Rig* rig = rigs.back().get();
  registerRig(name, rig);
  if (!subdivided) return;
  rigs.push_back(std::make_unique<Rig>(subdivideRig(*rig)));
  registerRig(name + "_x4", rigs.back().get());
}

/// The console output, plus each benchmark's real time per frame (ms) for the table.
class Recorder : public benchmark::ConsoleReporter {
 public:
  Recorder() : ConsoleReporter(isatty(fileno(stdout)) ? OO_Color : OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && !r.error_occurred)
        ms[r.run_name.function_name] = r.GetAdjustedRealTime();  // the unit is ms
  }
  std::map<std::string, double> ms;
};

void printTable(const std::map<std::string, double>& ms) {
  auto time = [&](const std::string& method, const std::string& model) {
    const auto it = ms.find(method + "/" + model);
    return it == ms.end() ? -1.0 : it->second;
  };
  std::printf("\n%-16s %8s %8s %10s %10s %10s %10s %10s %9s %9s %11s\n", "model", "vertices",
              "welded", "lbs ms", "dqs ms", "mush ms", "impl. ms", "track ms", "dqs/lbs",
              "impl/lbs", "track/impl");
  for (const Model& m : models()) {
    const double l = time("lbs", m.name), d = time("dqs", m.name), i = time("implicit", m.name);
    const double dm = time("deltamush", m.name), tr = time("implicit-tracking", m.name);
    if (l < 0.0 && d < 0.0 && i < 0.0 && dm < 0.0 && tr < 0.0) continue;
    std::printf("%-16s %8zu %8zu %10.3f %10.3f %10.3f %10.2f %10.2f %9.1f %9.1f %11.2f\n",
                m.name.c_str(), m.vertices, m.welded, l, d, dm, i, tr, l > 0.0 ? d / l : 0.0,
                l > 0.0 ? i / l : 0.0, i > 0.0 ? tr / i : 0.0);
  }
  // Growth with the mesh: the subdivided models against their originals.
  for (const Model& sub : models()) {
    const size_t cut = sub.name.size() >= 3 ? sub.name.size() - 3 : 0;
    if (sub.name.compare(cut, 3, "_x4") != 0) continue;
    const std::string base = sub.name.substr(0, cut);
    const auto orig = std::find_if(models().begin(), models().end(),
                                   [&](const Model& m) { return m.name == base; });
    if (orig == models().end()) continue;
    std::printf("%s / %s: vertices x%.2f (welded x%.2f); time", sub.name.c_str(), base.c_str(),
                static_cast<double>(sub.vertices) / static_cast<double>(orig->vertices),
                static_cast<double>(sub.welded) / static_cast<double>(orig->welded));
    for (const char* method : {"lbs", "dqs", "deltamush", "implicit"}) {
      const double a = time(method, base), b = time(method, sub.name);
      if (a > 0.0 && b > 0.0) std::printf(" %s x%.2f", method, b / a);
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  // ISOSKIN_BENCH_THREADS=N caps TBB's threads (1: the single-core cost, less disturbed by load).
  std::unique_ptr<tbb::global_control> threads;
  if (const char* n = std::getenv("ISOSKIN_BENCH_THREADS"))
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<size_t>(std::max(1, std::atoi(n))));
  static const Rig arm = makeArmRig();
  registerRig("default_arm", &arm);
  registerModel("mannequiny", "mannequiny/mannequiny.glb", true);
  registerModel("pab_arnaud", "pab_generic_man/arnaud.fbx");
  registerModel("cesium_man", "cesium_man/cesium_man.gltf");
  registerModel("male", "quaternius_smooth_male/Smooth_Male_Casual.fbx");
  benchmark::Initialize(&argc, argv);
  Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  printTable(recorder.ms);
  benchmark::Shutdown();
  return 0;
}
