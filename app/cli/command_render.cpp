// `isoskin-cli render`: the inspector's VTK scene, offscreen to PNG, optionally compared with a
// reference image (the render regression tests run through it).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/base/params.h"
#include "isoskin/fields/field_bake.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/ui/offscreen.h"
#include "isoskin/ui/rig_scene.h"
#include "isoskin/ui/scene.h"
#include "isoskin/ui/scene_focus.h"
#include "render_common.h"

namespace isoskin::cli {

namespace {

std::vector<std::string> splitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ','))
    if (!word.empty()) out.push_back(word);
  return out;
}

ui::LayerSet parseLayers(const std::string& text) {
  ui::LayerSet set;
  for (const std::string& word : splitCommas(text)) {
    ui::Layer layer;
    if (!ui::parseLayer(word, layer)) {
      std::string known;
      for (size_t i = 0; i < ui::kLayerCount; ++i)
        known += std::string(i ? ", " : "") + ui::layerName(static_cast<ui::Layer>(i));
      throw InputError("--layers", "unknown layer '" + word + "' (expected " + known + ")");
    }
    set.set(layer, true);
  }
  return set;
}

// "AZIMUTH[,ELEVATION]" in degrees; InputError naming --view otherwise.
std::pair<double, double> parseView(const std::string& text) {
  const std::vector<std::string> parts = splitCommas(text);
  double v[2] = {0.0, 0.0};
  bool ok = !parts.empty() && parts.size() <= 2;
  for (size_t i = 0; ok && i < parts.size(); ++i) {
    char* end = nullptr;
    v[i] = std::strtod(parts[i].c_str(), &end);
    ok = end != parts[i].c_str() && *end == '\0' && std::isfinite(v[i]);
  }
  if (!ok || std::abs(v[0]) > 360.0 || std::abs(v[1]) > 90.0)
    throw InputError("--view", "'" + text +
                                   "': expected AZIMUTH[,ELEVATION] in degrees, azimuth within "
                                   "+-360 and elevation within +-90");
  return {v[0], v[1]};
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  struct Options {
    PoseOptions pose;
    ImageOptions image;
    std::string method = "lbs";
    std::string layers = "mesh";
    std::string params;
    std::string fields;
    std::string bone;
    std::string focus;
    std::string view;
    double h = -1.0;
    int resolution = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render the inspector's scene offscreen to PNG (and compare with a reference)");
  addPoseOptions(cmd, o->pose);
  cmd->add_option("--method", o->method,
                  "Skinning method lbs, dqs or implicit (bakes the fields, or reads --fields); two "
                  "separated by a comma are shown side by side")
      ->default_val("lbs")
      ->check(
          [](const std::string& text) {
            const std::vector<std::string> m = splitCommas(text);
            if (m.empty() || m.size() > 2) return std::string("expected one or two methods");
            for (const std::string& w : m)
              if (w != "lbs" && w != "dqs" && w != "implicit")
                return "unknown method '" + w + "' (lbs, dqs or implicit)";
            return std::string();
          },
          "METHOD[,METHOD]");
  cmd->add_option("--layers", o->layers,
                  "Comma-separated layers: mesh, skeleton, culling, samples, isosurfaces (these "
                  "three fit or bake the fields first), correction, stops (the implicit "
                  "deformer's corrections)")
      ->default_val("mesh");
  cmd->add_option("--params", o->params, "Implicit-skinning parameters (JSON) for the fields");
  cmd->add_option("--fields", o->fields,
                  "Baked fields (.vdb from isoskin-cli bake) instead of baking them here");
  cmd->add_option("--bone", o->bone, "Show only this bone's slab, samples and iso-surface");
  cmd->add_option("--focus", o->focus,
                  "Show only the skin around this joint (the skin of its bone, its parent's and "
                  "its children's within a bone's length of it), framed close; the mesh, "
                  "skeleton, correction and stops layers");
  cmd->add_option("--view", o->view,
                  "AZIMUTH[,ELEVATION] in degrees: the camera turned about the model's up axis "
                  "(90: from the right of the default view) and raised (positive: from above)");
  cmd->add_option("--h", o->h,
                  "Culling parameter h (overrides the parameters' sampling.h): a bone keeps "
                  "vertices with h < t < 1 - h")
      ->check(CLI::Range(0.0, 0.49));
  cmd->add_option("--resolution", o->resolution,
                  "Voxels along a field's longest side (overrides field.resolution)")
      ->check(CLI::Range(8, 256));
  addImageOptions(cmd, o->image);
  return [o]() {
    const ui::RenderBackend backend = resolveBackend(o->image);
    const ui::ImageSize size = ui::parseImageSize(o->image.size);
    const ui::LayerSet layers = parseLayers(o->layers);
    const std::vector<std::string> methods = splitCommas(o->method);
    if ((layers[ui::Layer::Correction] || layers[ui::Layer::StopReasons]) &&
        std::find(methods.begin(), methods.end(), "implicit") == methods.end())
      throw InputError("--layers",
                       "the correction and stops layers show the implicit deformer's "
                       "per-vertex corrections: give --method implicit (alone or beside another)");
    ImplicitSkinningParams params = loadParamsOption(o->params);
    if (o->h >= 0.0) params.sampling.h = o->h;
    if (o->resolution > 0) params.field.resolution = o->resolution;
    validateParams(params, o->params.empty() ? "parameters" : o->params);
    const PosedRig posed = loadPosedRig(o->pose);

    const bool implicit = std::find(methods.begin(), methods.end(), "implicit") != methods.end();
    const bool needSamples =
        layers[ui::Layer::Culling] || layers[ui::Layer::Samples] || layers[ui::Layer::IsoSurfaces];
    std::unique_ptr<ui::RigFields> fields;
    if (needSamples) {
      std::vector<std::string> warnings;
      fields =
          std::make_unique<ui::RigFields>(ui::makeRigFields(posed.rig, params.sampling, warnings));
      printWarnings(warnings);
    }
    std::unique_ptr<BakedFields> baked;
    if (implicit || layers[ui::Layer::IsoSurfaces]) {
      if (!o->fields.empty()) {
        baked = std::make_unique<BakedFields>(loadFieldsOption(o->fields, &posed.rig));
      } else {
        std::vector<std::string> warnings;
        baked = std::make_unique<BakedFields>(
            fitAndBakeFields(posed.rig, params, noProgress(), fields ? nullptr : &warnings));
        printWarnings(warnings);
      }
      if (fields && layers[ui::Layer::IsoSurfaces]) ui::addIsoSurfaces(*fields, *baked);
    }
    std::vector<ui::MeshInstance> meshes;
    std::vector<Correction> corrections;
    size_t corrected = 0;
    for (const std::string& method : methods) {
      if (method == "implicit") {
        ImplicitDeformer deformer(posed.rig, *baked, params);
        std::vector<glm::vec3> positions;
        deformPosed(deformer, posed, positions);
        corrections = deformer.lastCorrections();
        corrected = meshes.size();
        meshes.push_back({"implicit", std::move(positions)});
      } else {
        meshes.push_back(
            {method == "lbs" ? "LBS" : "DQS", ui::skinnedPositions(posed.rig, posed.pose, method)});
      }
    }
    ui::SceneInput input = ui::makeRigScene(posed.rig, posed.pose, std::move(meshes), fields.get());
    input.correctedMesh = corrected;
    ui::setCorrections(input, corrections);
    if (!o->bone.empty()) {
      for (size_t b = 0; b < input.bones.size(); ++b)
        if (input.bones[b].name == o->bone) input.selectedBone = static_cast<int>(b);
      if (input.selectedBone < 0)
        throw InputError("--bone", "the model has no bone '" + o->bone + "'");
    }
    if (!o->focus.empty()) {
      const int joint = posed.rig.findJoint(o->focus);
      if (joint < 0) throw InputError("--focus", "the model has no joint '" + o->focus + "'");
      const glm::vec3 at = input.skeleton.positions.at(static_cast<size_t>(joint));
      const std::vector<bool> keep = ui::skinAroundJoint(posed.rig, input.meshes.front().positions,
                                                         joint, at, input.skeleton.positions);
      input = ui::cropScene(input, keep, "--focus " + o->focus);
    }
    if (!o->view.empty()) {
      const auto [azimuth, elevation] = parseView(o->view);
      ui::turnView(input, azimuth, elevation);
    }
    ui::Scene scene;
    scene.setInput(std::move(input));
    scene.setLayers(layers);
    ui::renderScenePng(scene, size, backend, o->image.output);
    std::printf("wrote %s (%dx%d, %s, %s, layers %s, backend %s)\n", o->image.output.c_str(),
                size.width, size.height, o->method.c_str(), posed.description.c_str(),
                o->layers.c_str(), ui::renderBackendName(backend));
    return checkAgainstReference(o->image);
  };
}

}  // namespace isoskin::cli
