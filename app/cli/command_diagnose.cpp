#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_inputs.h"
#include "commands.h"
#include "isoskin/base/error.h"
#include "isoskin/base/params.h"
#include "isoskin/fields/field_io.h"
#include "isoskin/implicit/correction_report.h"
#include "isoskin/implicit/implicit_deformer.h"
#include "isoskin/io/atomic_file.h"
#include "progress_line.h"
#include "render_common.h"

namespace isoskin::cli {

Command addDiagnoseCommand(CLI::App& app) {
  struct Options {
    PoseOptions pose;
    std::string params;
    std::string fields;
    std::string csv;
    std::string json;
    size_t top = 20;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "diagnose",
      "Correct one frame with implicit skinning and report every vertex's correction "
      "(magnitude, iterations, stop reason, final |f - iso|)");
  addPoseOptions(cmd, o->pose);
  cmd->add_option("--params", o->params, "Implicit-skinning parameters (JSON)");
  cmd->add_option("--fields", o->fields, "Baked fields (.vdb from 'bake') instead of baking here");
  cmd->add_option("--csv", o->csv, "Write the per-vertex table as CSV");
  cmd->add_option("--json", o->json, "Write the summary and the per-vertex table as JSON");
  cmd->add_option("--top", o->top, "Print the N most corrected vertices")->default_val(20);
  return [o]() {
    const ImplicitSkinningParams params = loadParamsOption(o->params);
    const PosedRig posed = loadPosedRig(o->pose);
    const Rig& rig = posed.rig;
    ProgressLine progress;
    ImplicitDeformer deformer(rig, fieldsFor(rig, params, o->fields, progress), params);
    std::vector<glm::vec3> out;
    deformPosed(deformer, posed, out);

    const CorrectionFrame frame{deformer.lastCorrections(), deformer.lastBase(),
                                deformer.restIso()};
    const CorrectionSummary summary =
        summariseCorrections(frame.corrections, rig.boundingDiagonal());
    std::printf("%s, %s, implicit from %s, %s\n", rig.name.c_str(), posed.description.c_str(),
                baseMethodName(params.correction.base), correctionModeName(params.correction.mode));
    std::fputs(correctionSummaryText(rig, frame, summary, o->top).c_str(), stdout);
    std::fputs(selfIntersectionText(rig, makeQualityRest(rig), frame, o->top).c_str(), stdout);
    if (!o->csv.empty()) {
      writeCorrectionsCsv(o->csv, rig, frame);
      std::printf("wrote %zu rows to %s\n", frame.corrections.size(), o->csv.c_str());
    }
    if (!o->json.empty()) {
      const nlohmann::json context = {{"model", rig.name},
                                      {"pose", posed.description},
                                      {"params", nlohmann::json::parse(paramsToJson(params))}};
      AtomicFile file(o->json);
      file.stream() << correctionsJson(rig, frame, summary, context).dump(1) << "\n";
      file.commit();
      std::printf("wrote %s\n", o->json.c_str());
    }
    return kOk;
  };
}

}  // namespace isoskin::cli
