#pragma once
// The rig: the one skinned mesh, its skeleton, sparse weights and animation clips.
//
// Frames. The *model frame* is the frame in which the rest (bind) positions and the inverse
// bind matrices are expressed; skinned positions come out in the same frame. For glTF it is the
// skin's frame (the mesh node's own transform is ignored, as the glTF spec says); for FBX and
// COLLADA it is the scene root's frame (the mesh node's global transform is folded into the
// rest positions and the inverse bind matrices). Units are the file's own: the models here
// differ in scale by 100x, so algorithms use lengths relative to the bounding-box diagonal.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "isoskin/rig/animation.h"
#include "isoskin/rig/source_surface.h"
#include "isoskin/rig/transform.h"

namespace isoskin {

struct RestMesh;  // rest_mesh.h

/// A node of the transform hierarchy: a joint, or a node above joints (an armature, a root
/// that carries the character's motion, a helper between two joints). Clips animate nodes.
struct Node {
  std::string name;
  int parent = -1;      // index into Rig::nodes, always smaller than this node's own
  Transform restLocal;  // rest transform relative to the parent node (the file's node TRS)
};

/// A joint of the skin: a node whose transform moves vertices.
struct Joint {
  std::string name;
  int node = -1;                // index into Rig::nodes
  int parent = -1;              // nearest ancestor that is a joint (Rig::joints index), or -1;
                                // always smaller than this joint's own index
  glm::mat4 inverseBind{1.0f};  // model frame -> this joint's frame at bind time
};

/// Sparse per-vertex weights in compressed rows: the influences of vertex v are
/// joints[offsets[v] .. offsets[v+1]) with matching weights. Any number per vertex.
struct SparseWeights {
  std::vector<uint32_t> offsets{0};  // size vertexCount + 1
  std::vector<uint32_t> joints;
  std::vector<float> weights;

  size_t vertexCount() const { return offsets.size() - 1; }
  uint32_t influenceCount(size_t v) const { return offsets[v + 1] - offsets[v]; }
};

/// One mesh of the file (a glTF primitive, an FBX/COLLADA mesh) inside the merged mesh.
struct SourceMesh {
  std::string name;
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  uint32_t firstTriangle = 0;
  uint32_t triangleCount = 0;
};

/// Welding of seam duplicates by position, for topology. Output keeps the original vertices.
struct Welding {
  std::vector<uint32_t> toWelded;  // per original vertex: its welded vertex id
  uint32_t weldedCount = 0;
};

struct Rig {
  std::string name;
  std::string sourcePath;                // empty for rigs built in code
  std::vector<glm::vec3> restPositions;  // model frame, bind pose, in the file's vertex order
  std::vector<glm::uvec3> triangles;     // indices into restPositions, counter-clockwise outward
  std::vector<Node> nodes;               // the joints' nodes and their ancestors, parents first
  std::vector<Joint> joints;             // parents before children
  SparseWeights weights;                 // one row per rest position
  std::vector<AnimationClip> clips;
  std::vector<SourceMesh> meshes;  // the map back to the file's layout
  Welding welding;
  /// The welded rest mesh (rest_mesh.h: one-rings, fans, edges, components, normals), built
  /// with the welding by weldAndBuildMesh. Read it through restMeshOf(rig), which builds a new
  /// one where the rig was edited since.
  std::shared_ptr<const RestMesh> mesh;
  SourceSurface surface;  // for export only: normals, UVs, materials (empty for rigs built in code)

  size_t vertexCount() const { return restPositions.size(); }
  /// Index of the joint with that name, or -1.
  int findJoint(const std::string& name) const;
  /// Index of the node with that name, or -1.
  int findNode(const std::string& name) const;
  /// Index of the clip named `nameOrIndex`, else with that decimal index, else the one clip
  /// whose action name is `nameOrIndex` (what follows the last '|' of Blender's
  /// "Armature|Action" names, as FBX and glTF exports write them); -1 when none, or when
  /// several clips have that action name.
  int findClip(const std::string& nameOrIndex) const;
  /// "no clip 'NAME' (clips: 'A', 'B', ...)" for a findClip that gave -1: what an error says.
  std::string missingClip(const std::string& nameOrIndex) const;
  /// Length of the rest positions' bounding-box diagonal (model units).
  float boundingDiagonal() const;
};

/// Checks the invariants the engine relies on and throws InputError naming `source` and the
/// first problem found: sizes, index ranges, parent order, finite data, a weight per vertex.
void validateRig(const Rig& rig, const std::string& source);

}  // namespace isoskin
