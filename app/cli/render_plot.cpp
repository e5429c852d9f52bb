// `isoskin-cli plot`: the Figure-3 style chart (a bar per vertex and a histogram) rendered with
// VTK's charts. The values are the implicit deformer's per-vertex correction magnitudes, the
// LBS-vs-DQS displacement per vertex (labelled so), or any per-vertex column read from a file.

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/base/params.h"
#include "isoskin/fields/fit_and_bake.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/ui/figure3.h"
#include "isoskin/ui/offscreen.h"
#include "isoskin/ui/rig_scene.h"
#include "render_common.h"

namespace isoskin::cli {

namespace {

// One value per line; of a line with commas, the last field; '#' lines and a header skipped.
std::vector<float> readValues(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "no such file");
  std::vector<float> values;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const size_t comma = line.find_last_of(',');
    const std::string field = comma == std::string::npos ? line : line.substr(comma + 1);
    try {
      size_t used = 0;
      values.push_back(std::stof(field, &used));
    } catch (const std::exception&) {
      if (values.empty() && number == 1) continue;  // a header
      throw InputError(path, "line " + std::to_string(number) + ": not a number: '" + field + "'");
    }
  }
  if (values.empty()) throw InputError(path, "no values");
  return values;
}

}  // namespace

Command addPlotCommand(CLI::App& app) {
  struct Options {
    PoseOptions pose;
    ImageOptions image;
    std::string values = "implicit";
    std::string params;
    int resolution = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Render the Figure-3 style per-vertex chart (bars + histogram) to PNG");
  addPoseOptions(cmd, o->pose);
  cmd->add_option("--values", o->values,
                  "'implicit' (the implicit deformer's |correction| per vertex at the pose: bakes "
                  "the fields first), 'lbs-dqs' (|LBS - DQS| per vertex) or a file with one value "
                  "per vertex (CSV: the last column)")
      ->default_val("implicit");
  cmd->add_option("--params", o->params, "Implicit-skinning parameters (JSON), for 'implicit'");
  cmd->add_option("--resolution", o->resolution,
                  "Voxels along a field's longest side (overrides field.resolution)")
      ->check(CLI::Range(8, 256));
  addImageOptions(cmd, o->image);
  cmd->get_option("--size")->default_val("1000x450");
  return [o]() {
    const ui::RenderBackend backend = resolveBackend(o->image);
    const ui::ImageSize size = ui::parseImageSize(o->image.size);
    ui::PerVertexValues values;
    const PosedRig posed = loadPosedRig(o->pose);
    if (o->values == "implicit") {
      ImplicitSkinningParams params = loadParamsOption(o->params);
      if (o->resolution > 0) params.field.resolution = o->resolution;
      validateParams(params, o->params.empty() ? "parameters" : o->params);
      ImplicitDeformer deformer(posed.rig, fitAndBakeFields(posed.rig, params), params);
      std::vector<glm::vec3> positions;
      deformPosed(deformer, posed, positions);
      for (const Correction& c : deformer.lastCorrections())
        values.values.push_back(c.magnitude);
      values.title = "implicit correction per vertex, " + posed.description;
      values.valueLabel = "|correction| (model units)";
    } else if (o->values == "lbs-dqs") {
      const std::vector<glm::vec3> lbs = ui::skinnedPositions(posed.rig, posed.pose, "lbs");
      const std::vector<glm::vec3> dqs = ui::skinnedPositions(posed.rig, posed.pose, "dqs");
      values.values.resize(lbs.size());
      for (size_t i = 0; i < lbs.size(); ++i)
        values.values[i] = glm::distance(lbs[i], dqs[i]);
      values.title = "|LBS - DQS| per vertex, " + posed.description;
      values.valueLabel = "|LBS - DQS| (model units)";
    } else {
      values.values = readValues(o->values);
      if (values.values.size() != posed.rig.vertexCount())
        throw InputError(o->values, "has " + std::to_string(values.values.size()) +
                                        " values but the model has " +
                                        std::to_string(posed.rig.vertexCount()) + " vertices");
      values.title = "per-vertex values of " + o->values;
      values.valueLabel = "value";
    }
    ui::renderFigure3Png(values, size.width, size.height, backend, o->image.output);
    std::printf("wrote %s (%dx%d, %zu vertices, %s)\n", o->image.output.c_str(), size.width,
                size.height, values.values.size(), values.title.c_str());
    return checkAgainstReference(o->image);
  };
}

}  // namespace isoskin::cli
