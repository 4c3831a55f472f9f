#include "parameters/whatif_panel.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <algorithm>
#include <cmath>

#include "model/parameter_document.hpp"
#include "model/unit_text.hpp"

namespace rrw::ui {

namespace {
constexpr int kSteps = 1000;

int decimalsFor(double hi) {
  return std::clamp(4 - static_cast<int>(std::floor(std::log10(std::max(hi, 1e-9)))), 0, 5);
}
}  // namespace

WhatIfPanel::WhatIfPanel(ParameterDocument& doc, UnitSystem units, QWidget* parent)
    : QWidget(parent), doc_(doc), units_(units) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(6, 4, 6, 4);
  grid->setVerticalSpacing(3);
  grid->setColumnStretch(1, 1);
  rows_.reserve(8);
  auto param = [&](const char* key, double lo, double hi) {
    const ParameterInfo* info = findParameter(key);
    addRow(info, info->dimension, lo, hi);
  };
  // Ranges (imperial) span the thesis's setups with room on both sides.
  param("yaw_stiffness", 0, 1000);
  param("warp_stiffness", 0, 1500);
  param("creep_factor", 0.05, 1.5);
  param("conicity", 0.005, 0.3);
  param("load_per_wheel", 5, 80);
  param("warp_damping", 0, 10);
  param("yaw_damping", 0, 10);
  addRow(nullptr, Dimension::Speed, 1, 60);
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    Row& row = rows_[i];
    const int line = static_cast<int>(i);
    auto* label = new QLabel(row.info ? symbolHtml(row.info->symbol) : QStringLiteral("V"));
    label->setMinimumWidth(36);
    label->setToolTip(row.info ? parameterTooltip(*row.info)
                               : tr("Truck speed for the highlighted eigenvalues and the run"));
    grid->addWidget(label, line, 0);
    grid->addWidget(row.slider, line, 1);
    grid->addWidget(row.spin, line, 2);
    grid->addWidget(row.unit, line, 3);
  }
  grid->setRowStretch(static_cast<int>(rows_.size()), 1);
  connect(&doc_, &ParameterDocument::changed, this, &WhatIfPanel::refresh);
  setUnits(units);
}

void WhatIfPanel::addRow(const ParameterInfo* info, Dimension dim, double loImp, double hiImp) {
  Row row{info,
          dim,
          toSi(loImp, dim, UnitSystem::Imperial),
          toSi(hiImp, dim, UnitSystem::Imperial),
          new QSlider(Qt::Horizontal),
          new QDoubleSpinBox,
          new QLabel};
  row.slider->setRange(0, kSteps);
  row.slider->setObjectName(QStringLiteral("whatif_") +
                            (info ? QString::fromUtf8(info->key.data()) : QStringLiteral("speed")));
  row.slider->setMinimumWidth(90);
  row.spin->setKeyboardTracking(false);
  row.spin->setAlignment(Qt::AlignRight);
  row.spin->setMinimumWidth(78);
  row.unit->setMinimumWidth(60);
  rows_.push_back(row);
  const std::size_t index = rows_.size() - 1;
  connect(row.slider, &QSlider::sliderPressed, this, [this] { gesture_ = nextGesture_++; });
  connect(row.slider, &QSlider::sliderReleased, this, [this] { gesture_ = 0; });
  connect(row.slider, &QSlider::valueChanged, this,
          [this, index](int position) { onSlider(rows_[index], position); });
  connect(row.spin, &QDoubleSpinBox::valueChanged, this,
          [this, index](double v) { onSpin(rows_[index], v); });
}

void WhatIfPanel::setUnits(UnitSystem units) {
  units_ = units;
  for (Row& row : rows_) {
    const double hiShown = fromSi(row.hi, row.dimension, units);
    const QSignalBlocker block(row.spin);
    row.spin->setDecimals(decimalsFor(hiShown));
    // The field accepts the whole admissible range; the slider covers the useful part of it.
    double lo = fromSi(row.lo, row.dimension, units);
    double hi = hiShown * 10;
    if (row.info) {
      lo = std::max(0.0, fromSi(row.info->range.min, row.dimension, units));
      hi = std::min(hi, fromSi(row.info->range.max, row.dimension, units));
    }
    row.spin->setRange(lo, hi);
    row.spin->setSingleStep(hiShown / 100);
    row.unit->setText(unitText(row.dimension, units));
    show(row, row.info ? doc_.value(*row.info) : speed_);
  }
}

void WhatIfPanel::setSpeed(double speed_si) {
  if (speed_si == speed_) return;
  speed_ = speed_si;
  show(rows_.back(), speed_si);
  emit speedChanged(speed_si);
}

QSlider* WhatIfPanel::slider(std::string_view key) const {
  for (const Row& row : rows_)
    if ((row.info && row.info->key == key) || (!row.info && key == "speed")) return row.slider;
  return nullptr;
}

void WhatIfPanel::show(Row& row, double si) {
  const QSignalBlocker a(row.slider), b(row.spin);
  const double f = (si - row.lo) / (row.hi - row.lo);
  row.slider->setValue(static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps)));
  row.spin->setValue(fromSi(si, row.dimension, units_));
}

void WhatIfPanel::refresh(const QString& key) {
  for (Row& row : rows_)
    if (row.info && (key.isEmpty() || key == QLatin1String(row.info->key.data())))
      show(row, doc_.value(*row.info));
}

void WhatIfPanel::onSlider(Row& row, int position) {
  const double si = row.lo + (row.hi - row.lo) * position / kSteps;
  {
    const QSignalBlocker block(row.spin);
    row.spin->setValue(fromSi(si, row.dimension, units_));
  }
  apply(row, si, row.slider->isSliderDown() ? gesture_ : 0);
}

void WhatIfPanel::onSpin(Row& row, double shown) {
  const double si = toSi(shown, row.dimension, units_);
  {
    const QSignalBlocker block(row.slider);
    const double f = (si - row.lo) / (row.hi - row.lo);
    row.slider->setValue(static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * kSteps)));
  }
  apply(row, si, 0);
}

void WhatIfPanel::apply(Row& row, double si, int gesture) {
  if (!row.info) {
    speed_ = si;
    emit speedChanged(si);
    return;
  }
  // Core refuses what is not admissible (e.g. a creep factor of 0); the controls snap back.
  if (!doc_.setValue(*row.info, si, gesture)) show(row, doc_.value(*row.info));
}

}  // namespace rrw::ui
