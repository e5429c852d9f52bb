#include "export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>

#include "isoskin/io/frame_sink.h"
#include "isoskin/ui/rig_document.h"

namespace isoskin::ui {

namespace {

struct Format {
  const char* key;
  const char* filter;  // for the file dialog
  const char* suffix;  // what a name without one gets
  const char* text;    // for the dialog's format line
};

const Format kFormats[] = {
    {"glb", "glTF 2.0 binary (*.glb)", ".glb", "glTF 2.0 binary"},
    {"gltf", "glTF 2.0 text (*.gltf)", ".gltf", "glTF 2.0 text, the buffer embedded"},
    {"pc2", "PC2 point cache (*.pc2)", ".pc2", "PC2 point cache"},
    {"mdd", "MDD point cache (*.mdd)", ".mdd", "MDD point cache"},
    {"obj", "OBJ frames, one file per frame (*.obj)", "_{frame}.obj",
     "OBJ frames: one file per frame, {frame} the zero-padded frame number"},
};
constexpr size_t kObj = 4;

const Format* formatOf(const QString& path) {
  if (path.contains("{frame}")) return &kFormats[kObj];
  const QString suffix = QFileInfo(path).suffix().toLower();
  for (size_t i = 0; i < kObj; ++i)
    if (suffix == kFormats[i].key) return &kFormats[i];
  return nullptr;
}

// The file dialog's answer in the format of its filter, unless it names a format itself: the
// suffix added, and for OBJ frames "_{frame}" put before ".obj".
QString withFormat(QString file, const Format& format) {
  if (formatOf(file) != nullptr) return file;
  if (&format == &kFormats[kObj] && file.endsWith(".obj", Qt::CaseInsensitive)) file.chop(4);
  return file + format.suffix;
}

bool isGltf(const Format* f) {
  return f == &kFormats[0] || f == &kFormats[1];
}

bool isCache(const Format* f) {
  return f == &kFormats[2] || f == &kFormats[3];
}

}  // namespace

ExportDialog::ExportDialog(const RigDocument& doc, QWidget* parent) : QDialog(parent) {
  setObjectName("exportDialog");
  setWindowTitle("Export animation");
  frameCount_ = doc.frameCount();
  fps_ = doc.fps();
  if (doc.clip() >= 0) clipName_ = doc.clips().value(doc.clip());
  const QSettings settings;

  path_ = new QLineEdit(this);
  path_->setObjectName("exportPath");
  path_->setMinimumWidth(380);
  auto* browseButton = new QPushButton("Browse...", this);
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(path_);
  fileRow->addWidget(browseButton);
  format_ = new QLabel(this);
  format_->setObjectName("exportFormat");

  method_ = new QComboBox(this);
  method_->setObjectName("exportMethod");
  method_->addItems({"implicit", "lbs", "dqs", "deltamush"});
  method_->setCurrentText(doc.method().split('|').last());

  gltf_ = new QComboBox(this);
  gltf_->setObjectName("exportGltfMode");
  gltf_->addItem("baked: every frame a morph target, no skin", "baked");
  gltf_->addItem("skinned: the skin and joint animation, corrective morph targets", "skinned");
  gltf_->setCurrentIndex(settings.value("export/gltf").toString() == "skinned" ? 1 : 0);
  axes_ = new QComboBox(this);
  axes_->setObjectName("exportCacheAxes");
  axes_->addItem("model: the file's axes (glTF: +Y up)", "model");
  axes_->addItem("blender: (x, -z, y), Mesh Cache's default axes fit a glTF import", "blender");
  axes_->setCurrentIndex(settings.value("export/axes").toString() == "blender" ? 1 : 0);

  auto spin = [this](const char* name, int lo, int hi, int value) {
    auto* s = new QSpinBox(this);
    s->setObjectName(name);
    s->setRange(lo, hi);
    s->setValue(value);
    s->setEnabled(hi > lo);
    connect(s, QOverload<int>::of(&QSpinBox::valueChanged), this, [this]() { refresh(); });
    return s;
  };
  first_ = spin("exportFirst", 0, frameCount_ - 1, 0);
  last_ = spin("exportLast", 0, frameCount_ - 1, frameCount_ - 1);
  step_ = spin("exportStep", 1, std::max(1, frameCount_ - 1), 1);
  auto* rangeRow = new QHBoxLayout;
  rangeRow->addWidget(first_);
  rangeRow->addWidget(new QLabel("to", this));
  rangeRow->addWidget(last_);
  rangeRow->addWidget(new QLabel("step", this));
  rangeRow->addWidget(step_);
  rangeRow->addStretch();
  frames_ = new QLabel(this);
  frames_->setObjectName("exportFrames");

  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons_->button(QDialogButtonBox::Ok)->setText("Export");
  connect(buttons_, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &ExportDialog::reject);

  auto* form = new QFormLayout(this);
  form->addRow("File", fileRow);
  form->addRow("", format_);
  form->addRow("Method", method_);
  form->addRow("glTF", gltf_);
  form->addRow("Cache axes", axes_);
  form->addRow("Frames", rangeRow);
  form->addRow("", frames_);
  form->addRow(buttons_);

  // The last export's folder and format, named after the model and its clip.
  const QString last = settings.value("export/lastPath").toString();
  const Format* format = formatOf(last);
  const QString folder = last.isEmpty() ? QDir::homePath() : QFileInfo(last).absolutePath();
  QString name = QFileInfo(doc.modelPath()).completeBaseName() + "_" +
                 (clipName_.isEmpty() ? QString("rest") : clipName_);
  name.replace(QRegularExpression("[^A-Za-z0-9_.-]"), "_");
  path_->setText(QDir(folder).filePath(name + (format ? format : &kFormats[0])->suffix));

  connect(browseButton, &QPushButton::clicked, this, [this]() { browse(); });
  connect(path_, &QLineEdit::textChanged, this, [this]() { refresh(); });
  refresh();
}

AnimationExport ExportDialog::choice() const {
  AnimationExport c;
  c.path = path_->text().trimmed();
  c.method = method_->currentText();
  c.gltfSkinned = gltf_->currentData().toString() == "skinned";
  c.blenderAxes = axes_->currentData().toString() == "blender";
  c.first = first_->value();
  c.last = last_->value();
  c.step = step_->value();
  return c;
}

void ExportDialog::refresh() {
  const AnimationExport c = choice();
  const Format* format = formatOf(c.path);
  format_->setText(format != nullptr ? QString(format->text)
                                     : QString("not an output format: use %1").arg(kOutputFormats));
  format_->setWordWrap(true);
  gltf_->setEnabled(isGltf(format));
  axes_->setEnabled(isCache(format));
  const int count = c.last >= c.first ? (c.last - c.first) / c.step + 1 : 0;
  if (clipName_.isEmpty())
    frames_->setText("no clip: the rest pose with the posing, one frame");
  else if (count == 0)
    frames_->setText("the first frame is after the last");
  else
    frames_->setText(QString("%1 of the %2 frames of clip %3 at %4 fps")
                         .arg(count)
                         .arg(frameCount_)
                         .arg(clipName_)
                         .arg(fps_, 0, 'g', 4));
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(format != nullptr && count > 0);
}

void ExportDialog::browse() {
  QStringList filters;
  for (const Format& f : kFormats)
    filters << f.filter;
  const Format* current = formatOf(path_->text());
  QString selected = current != nullptr ? current->filter : kFormats[0].filter;
  const QString file = QFileDialog::getSaveFileName(this, "Export animation", path_->text(),
                                                    filters.join(";;"), &selected);
  if (file.isEmpty()) return;
  const int f = std::max(0, static_cast<int>(filters.indexOf(selected)));
  path_->setText(withFormat(file, kFormats[f]));
}

void ExportDialog::accept() {
  const AnimationExport c = choice();
  QSettings settings;
  settings.setValue("export/lastPath", c.path);
  settings.setValue("export/gltf", c.gltfSkinned ? "skinned" : "baked");
  settings.setValue("export/axes", c.blenderAxes ? "blender" : "model");
  if (!onExport || onExport(c)) QDialog::accept();
}

}  // namespace isoskin::ui
