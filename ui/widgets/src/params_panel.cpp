#include "params_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

namespace isoskin::ui {

namespace {

QDoubleSpinBox* doubleBox(double lo, double hi, double step, int decimals, const char* tip) {
  auto* box = new QDoubleSpinBox;
  box->setRange(lo, hi);
  box->setSingleStep(step);
  box->setDecimals(decimals);
  box->setToolTip(QString::fromUtf8(tip));
  box->setKeyboardTracking(false);
  return box;
}

QSpinBox* intBox(int lo, int hi, const char* tip) {
  auto* box = new QSpinBox;
  box->setRange(lo, hi);
  box->setToolTip(QString::fromUtf8(tip));
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

ParamsPanel::ParamsPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  mode = new QComboBox;
  mode->addItems({"poisson", "all"});
  mode->setToolTip("HRBF centres: a Poisson-disk subset of each bone's kept vertices, or all");
  h = doubleBox(0.0, 0.45, 0.01, 3, "Culling: a bone keeps the vertices with h < t < 1 - h");
  perBone = intBox(4, 2000, "Target HRBF centres per bone (poisson mode)");
  resolution = intBox(8, 256, "Voxels along the longest side of a bone's field box");
  op = new QComboBox;
  op->addItems({"blend", "max"});
  op->setToolTip("Operator between a bone and its parent: gradient-based blend or union (max)");
  base = new QComboBox;
  base->addItems({"dqs", "lbs"});
  base->setToolTip("Base skinning the correction starts from");
  correction = new QComboBox;
  correction->setObjectName("correction");
  correction->addItems({"stateless", "tracking"});
  correction->setToolTip(
      "stateless: every frame corrects its base skinning; tracking: every frame starts from the "
      "previous one along the clip (deep bends keep their contacts), tracked in the background");
  poseStep = doubleBox(0.1, 90.0, 0.5, 1,
                       "Tracking: a posed rest pose (the posing sliders) and a clip's frame 0 are "
                       "tracked from the bind pose in steps of at most this many degrees; larger "
                       "is faster, smaller keeps a deep bend's skin apart "
                       "(tracking.bind_step_degrees)");
  poseStep->setObjectName("bind_step");
  sigma =
      doubleBox(0.01, 1.0, 0.05, 2, "Step of the march p += sigma (iso - f) grad f / |grad f|^2");
  epsilon = doubleBox(1e-6, 0.1, 1e-4, 5, "Converged when |f - iso| < epsilon");
  contact = doubleBox(1.0, 180.0, 5.0, 1, "Contact: the gradient turned by more than this (deg)");
  flat = doubleBox(0.0, 1.0, 1e-4, 5, "Flat gradient: |grad f| below this times 1/r");
  iterations = intBox(1, 1000, "Largest number of march steps per vertex and frame");
  form->addRow("sampling", mode);
  form->addRow("h", h);
  form->addRow("per bone", perBone);
  form->addRow("resolution", resolution);
  form->addRow("operator", op);
  form->addRow("base", base);
  form->addRow("correction", correction);
  form->addRow("pose step (deg)", poseStep);
  form->addRow("step (sigma)", sigma);
  form->addRow("epsilon", epsilon);
  form->addRow("contact (deg)", contact);
  form->addRow("flat gradient", flat);
  form->addRow("max iterations", iterations);
  auto changed = [this]() {
    if (!updating_ && onChanged) onChanged();
  };
  for (QComboBox* c : {mode, op, base, correction})
    connect(c, QOverload<int>::of(&QComboBox::currentIndexChanged), this, changed);
  for (QDoubleSpinBox* d : {h, poseStep, sigma, epsilon, contact, flat})
    connect(d, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, changed);
  for (QSpinBox* s : {perBone, resolution, iterations})
    connect(s, QOverload<int>::of(&QSpinBox::valueChanged), this, changed);
  setParams(ImplicitSkinningParams{});
}

void ParamsPanel::setParams(const ImplicitSkinningParams& p) {
  updating_ = true;
  shown_ = p;
  mode->setCurrentIndex(p.sampling.mode == SamplingMode::Poisson ? 0 : 1);
  h->setValue(p.sampling.h);
  perBone->setValue(p.sampling.perBone);
  resolution->setValue(p.field.resolution);
  op->setCurrentIndex(p.composition.jointOperator == CompositionOperator::Blend ? 0 : 1);
  base->setCurrentIndex(p.correction.base == BaseMethod::Dqs ? 0 : 1);
  correction->setCurrentIndex(p.correction.mode == CorrectionMode::Tracking ? 1 : 0);
  poseStep->setValue(p.tracking.bindStepDegrees);
  sigma->setValue(p.correction.sigma);
  epsilon->setValue(p.correction.epsilon);
  contact->setValue(p.correction.contactDegrees);
  flat->setValue(p.correction.flatGradient);
  iterations->setValue(p.correction.maxIterations);
  updating_ = false;
}

ImplicitSkinningParams ParamsPanel::params() const {
  ImplicitSkinningParams p = shown_;
  p.sampling.mode = mode->currentIndex() == 0 ? SamplingMode::Poisson : SamplingMode::All;
  p.sampling.h = h->value();
  p.sampling.perBone = perBone->value();
  p.field.resolution = resolution->value();
  p.composition.jointOperator =
      op->currentIndex() == 0 ? CompositionOperator::Blend : CompositionOperator::Max;
  p.correction.base = base->currentIndex() == 0 ? BaseMethod::Dqs : BaseMethod::Lbs;
  p.correction.mode =
      correction->currentIndex() == 1 ? CorrectionMode::Tracking : CorrectionMode::Stateless;
  p.tracking.bindStepDegrees = poseStep->value();
  p.correction.sigma = sigma->value();
  p.correction.epsilon = epsilon->value();
  p.correction.contactDegrees = contact->value();
  p.correction.flatGradient = flat->value();
  p.correction.maxIterations = iterations->value();
  return p;
}

}  // namespace isoskin::ui
