#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/base/params.h"
#include "isoskin/fields/bone_samples.h"
#include "isoskin/fields/field_bake.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/rest_fit.h"
#include "isoskin/rig/rig_import.h"
#include "progress_line.h"

namespace isoskin::cli {
namespace {

void printTable(const BakedFields& fields) {
  std::printf("%-24s %7s %4s %10s %9s %9s %9s %6s %7s %8s %8s\n", "bone", "samples", "caps", "r",
              "max|d|/r", "max angle", "voxels", "tiles", "MB", "fit ms", "bake ms");
  for (const BoneField& f : fields.bones) {
    const BoneFieldInfo& i = f.info();
    std::printf("%-24.24s %7zu %4zu %10.4g %9.2e %8.2f%s %9zu %6zu %7.2f %8.1f %8.1f\n",
                i.bone.c_str(), i.samples, i.endCaps, i.radius, i.fit.maxValueResidual / i.radius,
                i.fit.maxAngleDegrees, i.fit.regularised ? "*" : " ", i.activeVoxels, i.activeTiles,
                i.memoryBytes / 1e6, 1e3 * i.fitSeconds, 1e3 * i.bakeSeconds);
  }
}

// The distance of each bone's rest vertices to its own iso-surface, relative to r.
void printRestFit(const Rig& rig, const std::vector<BoneSamples>& samples,
                  const BakedFields& fields) {
  std::vector<double> kept, culled;
  for (const RestFit& fit : measureRestFit(rig, samples, fields))
    for (size_t k = 0; k < fit.distance.size(); ++k)
      (fit.culled[k] ? culled : kept).push_back(fit.distance[k]);
  const auto line = [](const char* what, const std::vector<double>& d) {
    std::printf("  %-16s %6zu vertices: median %.4f  p90 %.4f  p99 %.4f  max %.4f\n", what,
                d.size(), quantile(d, 0.5), quantile(d, 0.9), quantile(d, 0.99), quantile(d, 1.0));
  };
  std::printf("rest vertices to their own bone's iso-surface (|f - 1/2| / |grad f|, in r):\n");
  line("kept (centres)", kept);
  line("culled at joints", culled);
}

}  // namespace

Command addBakeCommand(CLI::App& app) {
  struct Options {
    std::string model;
    std::vector<std::string> anims;
    std::string paramsFile;
    std::string samples;
    int perBone = 0;
    double h = -1.0;
    int resolution = 0;
    double radiusScale = 0.0;
    std::string output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "bake", "Fit each bone's HRBF field, bake it into OpenVDB grids and save them as one .vdb");
  cmd->add_option("MODEL", o->model, "Model file (.gltf, .glb, .fbx, .dae) or 'default'")
      ->required();
  cmd->add_option("--anim", o->anims, "File whose clips bind to the model's joints by name");
  cmd->add_option("--params", o->paramsFile, "Parameters JSON (the options below override it)");
  cmd->add_option("--samples", o->samples, "Sampling mode (default poisson)")
      ->check(CLI::IsMember({"all", "poisson"}));
  cmd->add_option("--per-bone", o->perBone, "Poisson target centres per bone (default 50)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--h", o->h, "Culling parameter h: keep h < t < 1 - h (default 0.05)")
      ->check(CLI::Range(0.0, 0.49));
  cmd->add_option("--resolution", o->resolution,
                  "Voxels along the longest side of each support box (default 64)")
      ->check(CLI::Range(8, 256));
  cmd->add_option("--radius-scale", o->radiusScale,
                  "r = scale x the bone's farthest sample distance (default 1)")
      ->check(CLI::Range(0.05, 10.0));
  cmd->add_option("-o,--output", o->output, "OUT.vdb")->required();
  return [o]() {
    ImplicitSkinningParams params = loadParamsOption(o->paramsFile);
    if (!o->samples.empty())
      params.sampling.mode = o->samples == "all" ? SamplingMode::All : SamplingMode::Poisson;
    if (o->perBone > 0) params.sampling.perBone = o->perBone;
    if (o->h >= 0.0) params.sampling.h = o->h;
    if (o->resolution > 0) params.field.resolution = o->resolution;
    if (o->radiusScale > 0.0) params.field.radiusScale = o->radiusScale;
    validateParams(params, "the command line");

    const Rig rig = loadModel(o->model, o->anims);
    std::vector<std::string> warnings;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<BoneSamples> samples = selectSamples(rig, params.sampling, warnings);
    printWarnings(warnings);
    if (samples.empty()) throw InputError(o->model, "no bone carries enough vertices for a field");
    ProgressLine progress;
    const BakedFields fields = bakeFields(rig, samples, params, progress);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    saveFields(o->output, fields);

    printTable(fields);
    std::printf("* regularised least-squares fit (samples nearly coincide)\n");
    printRestFit(rig, samples, fields);
    size_t bytes = 0;
    for (const BoneField& f : fields.bones)
      bytes += f.info().memoryBytes;
    std::printf("%zu fields (%s, resolution %d) in %.2f s wall, %.1f MB in memory; wrote %s\n",
                fields.bones.size(), samplingModeName(params.sampling.mode),
                params.field.resolution, seconds, bytes / 1e6, o->output.c_str());
    return kOk;
  };
}

}  // namespace isoskin::cli
