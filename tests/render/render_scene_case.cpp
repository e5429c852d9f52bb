// Render cases of the scene's correction layers, which the CLI shows only for the implicit
// deformer. Here they are fed a stand-in, so the scene's colour map, scalar bar and stop-reason
// colours are tested before (and independently of) the deformer: the correction of each vertex
// is its DQS - LBS displacement at the 120-degree bend, and its stop reason is chosen by rule
// (converged below 10% of the largest magnitude, then contact, max iterations, worse step, flat
// gradient by band). Never shown to users as implicit output.
//
//   isoskin_render_scene_case correction|stops [--size WxH] -o OUT.png
//                             [--reference BASE.png --threshold FRACTION]

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "isoskin/base/error.h"
#include "isoskin/rig/animation.h"
#include "isoskin/rig/default_rig.h"
#include "isoskin/rig/pose.h"
#include "isoskin/ui/offscreen.h"
#include "isoskin/ui/rig_scene.h"
#include "isoskin/ui/scene.h"

namespace {

int run(int argc, char** argv) {
  if (argc < 2) throw isoskin::InputError("usage", "CASE (correction or stops) -o OUT.png");
  const std::string which = argv[1];
  std::string out, reference, size = "400x300";
  double threshold = 0.002;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "-o")
      out = value;
    else if (key == "--reference")
      reference = value;
    else if (key == "--threshold")
      threshold = std::stod(value);
    else if (key == "--size")
      size = value;
    else
      throw isoskin::InputError(key, "unknown option");
  }
  if (out.empty()) throw isoskin::InputError("-o", "required");
  isoskin::ui::Layer layer;
  if (which == "correction")
    layer = isoskin::ui::Layer::Correction;
  else if (which == "stops")
    layer = isoskin::ui::Layer::StopReasons;
  else
    throw isoskin::InputError(which, "unknown case (correction or stops)");

  const isoskin::Rig rig = isoskin::makeArmRig();
  const isoskin::AnimationClip& bend = rig.clips.at(static_cast<size_t>(rig.findClip("bend")));
  const isoskin::Pose pose = isoskin::clipPose(rig, bend, bend.duration);
  const std::vector<glm::vec3> lbs = isoskin::ui::skinnedPositions(rig, pose, "lbs");
  const std::vector<glm::vec3> dqs = isoskin::ui::skinnedPositions(rig, pose, "dqs");
  std::vector<isoskin::Correction> corrections(lbs.size());
  float largest = 0.0f;
  for (size_t i = 0; i < lbs.size(); ++i) {
    corrections[i].displacement = dqs[i] - lbs[i];
    corrections[i].magnitude = glm::length(corrections[i].displacement);
    largest = std::max(largest, corrections[i].magnitude);
  }
  for (isoskin::Correction& c : corrections) {
    const float r = largest > 0.0f ? c.magnitude / largest : 0.0f;
    const int band = r < 0.1f ? 0 : std::min(4, 1 + static_cast<int>((r - 0.1f) / 0.225f));
    c.stop = static_cast<isoskin::StopReason>(band);
  }
  isoskin::ui::SceneInput input = isoskin::ui::makeRigScene(rig, pose, {{"LBS", lbs}});
  isoskin::ui::setCorrections(input, corrections);
  isoskin::ui::Scene scene;
  scene.setInput(std::move(input));
  isoskin::ui::LayerSet layers = isoskin::ui::LayerSet::defaults();
  layers.set(layer, true);
  scene.setLayers(layers);
  isoskin::ui::renderScenePng(scene, isoskin::ui::parseImageSize(size),
                              isoskin::ui::RenderBackend::Auto, out);
  std::printf("wrote %s (%s layer, stand-in corrections)\n", out.c_str(), which.c_str());
  if (reference.empty()) return 0;
  const isoskin::ui::ImageComparison c =
      isoskin::ui::compareImages(out, reference, isoskin::ui::diffPathFor(out));
  if (!c.sameSize) {
    std::fprintf(stderr, "error: %s is %dx%d, the reference %dx%d\n", out.c_str(), c.width,
                 c.height, c.refWidth, c.refHeight);
    return 1;
  }
  std::printf("%.4f%% of pixels differ (threshold %.4f%%)\n", 100.0 * c.differingFraction,
              100.0 * threshold);
  return c.differingFraction <= threshold ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
