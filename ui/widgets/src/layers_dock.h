#pragma once
// The Layers dock and the layer actions: one checkable action per layer (Ctrl+1 to Ctrl+7,
// named "layer_<name>"), shown in the Layers menu and as check boxes in this dock (hidden at
// first: the Panels menu shows it).

#include <QDockWidget>

#include "isoskin/ui/scene_input.h"

class QAction;

namespace isoskin::ui {

class RigDocument;

class LayersDock : public QDockWidget {
 public:
  LayersDock(RigDocument& document, QWidget* parent);
  QAction* action(Layer layer) const { return actions_[static_cast<size_t>(layer)]; }

 private:
  void showLayers();

  RigDocument& doc_;
  QAction* actions_[kLayerCount] = {};
};

}  // namespace isoskin::ui
