#pragma once
// What File > Export animation writes: the choices of the export dialog, run by
// MainWindow::exportAnimation on the document's model, clip, frame rate and posing. Qt and plain
// data only.

#include <QString>

namespace isoskin::ui {

struct AnimationExport {
  /// .glb or .gltf (glTF 2.0), .pc2 or .mdd (point cache), or a name with {frame} (one OBJ per
  /// frame, the number zero-padded to 4 digits): isoskin/io/frame_sink.h.
  QString path;
  /// One method: "implicit", "lbs", "dqs" or "deltamush".
  QString method = "implicit";
  /// glTF only: the source's skin and joint animation with the correction as corrective morph
  /// targets, instead of every frame baked as a morph target.
  bool gltfSkinned = false;
  /// PC2 and MDD only: positions in Blender's axes after a glTF import (x, -z, y) instead of the
  /// model's.
  bool blenderAxes = false;
  /// Frames of the document's clip at its frame rate, first to last inclusive, every step-th
  /// (0 to 0 for the rest pose).
  int first = 0;
  int last = 0;
  int step = 1;
};

}  // namespace isoskin::ui
