#include "layers_dock.h"

#include <QAction>
#include <QCheckBox>
#include <QVBoxLayout>

#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

namespace {

const char* layerTitle(Layer l) {
  switch (l) {
    case Layer::Mesh:
      return "&Mesh";
    case Layer::Skeleton:
      return "S&keleton";
    case Layer::IsoSurfaces:
      return "&Iso-surfaces";
    case Layer::Culling:
      return "&Culling regions";
    case Layer::Samples:
      return "HRBF &samples";
    case Layer::Correction:
      return "C&orrection magnitude";
    case Layer::StopReasons:
      return "S&top reasons";
  }
  return "?";
}

}  // namespace

LayersDock::LayersDock(RigDocument& document, QWidget* parent)
    : QDockWidget("Layers", parent), doc_(document) {
  setObjectName("layersDock");
  auto* boxes = new QWidget;
  auto* bl = new QVBoxLayout(boxes);
  for (size_t l = 0; l < kLayerCount; ++l) {
    const auto layer = static_cast<Layer>(l);
    auto* a = new QAction(layerTitle(layer), this);
    a->setCheckable(true);
    a->setChecked(doc_.layers()[layer]);
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(l + 1)));
    a->setObjectName(QString("layer_") + layerName(layer));
    connect(a, &QAction::toggled, &doc_,
            [this, layer](bool on) { doc_.setLayerVisible(layer, on); });
    actions_[l] = a;
    // The menu's mnemonics are for the menu: the box shows the plain title.
    auto* box = new QCheckBox(QString(layerTitle(layer)).remove('&'));
    box->setObjectName(QString("layerBox_") + layerName(layer));
    box->setChecked(a->isChecked());
    connect(a, &QAction::toggled, box, &QCheckBox::setChecked);
    connect(box, &QCheckBox::toggled, a, &QAction::setChecked);
    bl->addWidget(box);
  }
  bl->addStretch(1);
  setWidget(boxes);
  connect(&doc_, &RigDocument::layersChanged, this, &LayersDock::showLayers);
}

void LayersDock::showLayers() {
  for (size_t l = 0; l < kLayerCount; ++l)
    actions_[l]->setChecked(doc_.layers().on[l]);
}

}  // namespace isoskin::ui
