#pragma once
// The scene as plain data: everything the rig inspector and the headless renderer can show,
// filled from core (rig, pose, skinning, bones, fields, corrections) without VTK or Qt. Each
// layer is optional: an empty vector shows nothing. All positions are in the posed model frame
// (see isoskin/rig.h) unless a struct carries its own `transform`.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/fields/iso_surface.h"
#include "isoskin/implicit/correction.h"

namespace isoskin::ui {

/// The layers, each toggled on its own. Names (layerName) are the CLI's --layers words.
enum class Layer : uint8_t {
  Mesh,         // the skinned mesh of each method (MeshInstance)
  Skeleton,     // joints and bones, drawn on top of everything
  IsoSurfaces,  // per-bone iso-surfaces (BoneSurface), per-bone colour, translucent
  Culling,      // per-bone kept slab h < t < 1-h and the culled vertices (BoneCulling)
  Samples,      // HRBF samples with their normals (BoneSamples)
  Correction,   // per-vertex correction magnitude as a colour map on the mesh + scalar bar
  StopReasons,  // per-vertex stop reason as coloured points + legend
};
constexpr size_t kLayerCount = 7;
/// "mesh", "skeleton", "isosurfaces", "culling", "samples", "correction", "stops".
const char* layerName(Layer layer);
/// The layer named `name` (as layerName, or "iso"); false when none.
bool parseLayer(const std::string& name, Layer& layer);

/// Which layers are shown.
struct LayerSet {
  std::array<bool, kLayerCount> on{};
  bool operator[](Layer l) const { return on[static_cast<size_t>(l)]; }
  void set(Layer l, bool value) { on[static_cast<size_t>(l)] = value; }
  bool operator==(const LayerSet& o) const { return on == o.on; }
  /// The default set: mesh only.
  static LayerSet defaults();
};

/// One skinned mesh: the positions of one method ("lbs", "dqs", later "implicit"), one per
/// vertex of SceneInput::triangles' index space. Several instances are laid side by side
/// (the first in place, the next ones shifted to the right of the view) and labelled.
struct MeshInstance {
  std::string label;                 // shown above the mesh when there are several
  std::vector<glm::vec3> positions;  // size = vertex count
};

/// Joints in the posed model frame; parents index `positions` (-1 for a root).
struct SkeletonInput {
  std::vector<std::string> names;
  std::vector<glm::vec3> positions;
  std::vector<int> parents;
};

/// A triangle mesh of its own (not the skin's index space): core's, as isoSurface returns it.
using isoskin::TriangleMesh;

/// The iso-surface (f = 1/2) of one bone's field, e.g. from volumeToMesh of its baked grid.
/// `transform` maps the mesh's positions into the posed model frame (for a field baked in the
/// bone's rest frame: the joint's global matrix at the pose).
struct BoneSurface {
  int bone = -1;  // index into SceneInput::bones (selects colour and isolation)
  TriangleMesh mesh;
  glm::mat4 transform{1.0f};
};

/// The HRBF centres of one bone and their unit normals (pointing out of the surface).
struct BoneSamples {
  int bone = -1;  // index into SceneInput::bones
  std::vector<glm::vec3> points;
  std::vector<glm::vec3> normals;  // same size as points
  glm::mat4 transform{1.0f};       // points/normals frame -> posed model frame
};

/// One bone's culling: the kept slab between t = tStart and t = tEnd of the posed segment
/// start -> end (a translucent cylinder of `radius`) and the vertices it culls (indices into
/// the mesh's vertices; drawn on MeshInstance 0). An end where no other field meets the bone is
/// not culled (t = 0 or 1 there), as in selectSamples.
struct BoneCulling {
  int bone = -1;  // index into SceneInput::bones
  glm::vec3 start{0.0f};
  glm::vec3 end{0.0f};
  float tStart = 0.05f;
  float tEnd = 0.95f;
  float radius = 0.0f;
  std::vector<uint32_t> culledVertices;
};

/// Why a vertex's correction stopped: core's enum (isoskin/correction.h), one definition.
using isoskin::kStopReasonCount;
using isoskin::StopReason;
/// The legend's words: core's stopReasonName with spaces ("max iterations").
std::string stopReasonLabel(StopReason reason);
/// RGB in [0, 1]: converged green, contact orange, max iterations red, worse step purple,
/// flat gradient blue.
glm::vec3 stopReasonColour(StopReason reason);

/// A bone for the bone list and the colours: name and its joint.
struct BoneInfo {
  std::string name;
  int joint = -1;
  glm::vec3 start{0.0f}, end{0.0f};  // the posed bone segment (drawn thick when selected)
};

struct SceneInput {
  std::vector<glm::uvec3> triangles;  // the skin's triangles, shared by every MeshInstance
  std::vector<MeshInstance> meshes;   // one per method; empty: no mesh
  SkeletonInput skeleton;
  std::vector<BoneInfo> bones;
  std::vector<BoneSurface> isoSurfaces;
  std::vector<BoneSamples> samples;
  std::vector<BoneCulling> culling;
  /// The mesh the correction layers, the highlighted vertex and picking refer to (the implicit
  /// one when methods are side by side); an index past the end reads as 0.
  size_t correctedMesh = 0;
  std::vector<float> correctionMagnitude;  // per vertex of that mesh, model units; or empty
  float correctionRange = 0.0f;            // colour-map maximum; 0: the largest magnitude
  std::vector<StopReason> stopReasons;     // per vertex of that mesh, or empty

  int selectedBone = -1;       // >= 0: only this bone's surface, samples and slab are shown
  int highlightedVertex = -1;  // >= 0: marked on the corrected mesh
  float isoOpacity = 0.5f;
  float meshOpacity = 1.0f;

  /// Camera hints (model frame): the direction the camera looks along and its up vector.
  /// Zero: look along -z with +y up.
  glm::vec3 viewDirection{0.0f};
  glm::vec3 viewUp{0.0f};
};

/// Per-bone colour (RGB in [0, 1]) from a fixed palette, cycling.
glm::vec3 boneColour(int bone);

/// Fills the correction layers (magnitude and stop reason per vertex of the corrected mesh) from
/// the deformer's records; an empty vector clears them.
void setCorrections(SceneInput& scene, const std::vector<Correction>& corrections);

}  // namespace isoskin::ui
