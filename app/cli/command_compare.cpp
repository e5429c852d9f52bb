#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/io/frame_range.h"
#include "isoskin/quality/quality_metrics.h"
#include "isoskin/rig/rig_import.h"
#include "progress_line.h"

namespace isoskin::cli {
namespace {

struct MethodResult {
  std::string method;
  QualitySummary summary;
};

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json resultJson(const MethodResult& r) {
  const QualitySummary& s = r.summary;
  nlohmann::json j = {{"method", r.method},
                      {"frames", s.frames},
                      {"mean_volume_ratio", optionalJson(s.meanVolumeRatio)},
                      {"worst_volume_ratio", optionalJson(s.worstVolumeRatio)},
                      {"mean_volume_error", optionalJson(s.meanVolumeError)},
                      {"mean_self_intersections", s.meanSelfIntersections},
                      {"max_self_intersections", s.maxSelfIntersections},
                      {"mean_edge_distortion", s.meanEdgeDistortion},
                      {"max_edge_distortion", s.maxEdgeDistortion},
                      {"max_jitter", optionalJson(s.maxJitter)},
                      {"mean_jitter", optionalJson(s.meanJitter)}};
  if (s.displacement) {
    j["max_displacement_from_lbs"] = s.displacement->max;
    j["mean_displacement_from_lbs"] = s.displacement->mean;
    j["max_displacement_from_lbs_relative"] = s.displacement->maxRelative;
  }
  return j;
}

std::string percent(const std::optional<double>& ratio) {
  if (!ratio) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f%%", 100.0 * *ratio);
  return text;
}

void printTable(const std::vector<MethodResult>& results) {
  std::printf("%-10s %7s %10s %10s %9s %11s %9s %10s %10s %9s %9s %12s %12s\n", "method", "frames",
              "volume", "worst vol", "vol err", "self-int", "max s-i", "edge mean", "edge max",
              "jitter", "max jit", "max d(LBS)", "mean d(LBS)");
  for (const MethodResult& r : results) {
    const QualitySummary& s = r.summary;
    std::printf("%-10s %7zu %10s %10s %9s %11.1f %9zu %10.4f %10.4f", r.method.c_str(), s.frames,
                percent(s.meanVolumeRatio).c_str(), percent(s.worstVolumeRatio).c_str(),
                percent(s.meanVolumeError).c_str(), s.meanSelfIntersections, s.maxSelfIntersections,
                s.meanEdgeDistortion, s.maxEdgeDistortion);
    if (s.maxJitter)
      std::printf(" %8.3f%% %8.3f%%", 100.0 * *s.meanJitter, 100.0 * *s.maxJitter);
    else
      std::printf(" %9s %9s", "-", "-");
    if (s.displacement)
      std::printf(" %11.3f%% %11.3f%%\n", 100.0 * s.displacement->maxRelative,
                  100.0 * s.displacement->meanRelative);
    else
      std::printf(" %12s %12s\n", "-", "-");
  }
  std::printf(
      "volume: enclosed volume of the closed welded components relative to rest (mean "
      "over frames; worst: farthest from 100%%; vol err: mean of |V / V0 - 1|); self-int: triangle "
      "pairs that intersect "
      "but do not at rest and share no vertex; edge: |l / l0 - 1|; jitter: a frame's largest "
      "|d(t) - 2 d(t-1) + d(t-2)| of a vertex, d its displacement from LBS, over the two frames "
      "before it, %% of the rest diagonal, the mean and the max over frames (a stateless method "
      "holding a pose has none); "
      "d(LBS): displacement from LBS, %% of the rest diagonal\n");
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  struct Options {
    ClipOptions in;
    std::string methods = "lbs,dqs,deltamush,implicit";
    std::string params;
    std::string fields;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Quality metrics per skinning method over a clip: volume, self-intersections, edge "
      "distortion, displacement from LBS");
  addClipOptions(cmd, o->in);
  cmd->add_option("--methods", o->methods, "Comma-separated: lbs, dqs, deltamush, implicit")
      ->default_val("lbs,dqs,deltamush,implicit");
  cmd->add_option("--params", o->params, "Implicit-skinning parameters (JSON)");
  cmd->add_option("--fields", o->fields, "Baked fields (.vdb from 'bake') instead of baking here");
  cmd->add_flag("--json", o->json, "Print JSON instead of the table");
  return [o]() {
    std::vector<std::string> methods;
    std::stringstream list(o->methods);
    for (std::string m; std::getline(list, m, ',');) {
      if (m != "lbs" && m != "dqs" && m != "deltamush" && m != "implicit")
        throw InputError("--methods",
                         "unknown method '" + m + "' (expected lbs, dqs, deltamush or implicit)");
      methods.push_back(m);
    }
    if (methods.empty()) throw InputError("--methods", "no method given");
    const ImplicitSkinningParams params = loadParamsOption(o->params);
    const Rig rig = loadModel(o->in.model, o->in.anims);
    if (rig.clips.empty()) throw InputError(o->in.model, "the model has no clip to compare over");
    const AnimationClip* clip = findClipOption(rig, o->in.clip);
    if (clip == nullptr) clip = &rig.clips.front();
    const FrameRange range = framesOption(o->in, clip);
    const double fps = o->in.fps;
    const PoseAtFrame poseAt = [&](int frame) {
      return clipPose(rig, *clip, static_cast<float>(frame / fps));
    };

    ProgressLine progress;
    const QualityRest rest = makeQualityRest(rig);
    std::unique_ptr<Deformer> lbs = makeBaseDeformer(rig, "lbs");
    std::vector<MethodResult> results;
    for (const std::string& m : methods) {
      std::unique_ptr<Deformer> method;
      if (m == "implicit") {
        method = std::make_unique<ImplicitDeformer>(
            rig, fieldsFor(rig, params, o->fields, progress), params);
      } else {
        method = makeBaseDeformer(rig, m);
      }
      const std::vector<QualityMetrics> frames =
          measureSequence(rest, range.frames(), poseAt, *method, lbs.get(), progress);
      results.push_back({m, summariseQuality(frames)});
    }

    if (o->json) {
      nlohmann::json j = {{"model", rig.name},
                          {"clip", clip->name},
                          {"frames", range.frames().size()},
                          {"closed_components", rest.closedComponentCount()},
                          {"components", rest.componentCount()},
                          {"methods", nlohmann::json::array()}};
      for (const MethodResult& r : results)
        j["methods"].push_back(resultJson(r));
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s, clip %s, %zu frames (%s); %zu of %zu welded components closed\n",
                  rig.name.c_str(), clip->name.c_str(), range.frames().size(),
                  o->in.frames.empty() ? "the whole clip" : o->in.frames.c_str(),
                  rest.closedComponentCount(), rest.componentCount());
      printTable(results);
    }
    return kOk;
  };
}

}  // namespace isoskin::cli
