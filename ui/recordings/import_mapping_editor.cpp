#include "recordings/import_mapping_editor.hpp"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <algorithm>

#include "model/recording_preview.hpp"
#include "rrw/recording_text.hpp"

namespace rrw::ui {

namespace {

constexpr int kNumberWidth = 86;

QString sensorTitle(Sensor s) {
  switch (s) {
    case Sensor::LateralFront: return QObject::tr("Lateral front y_f");
    case Sensor::LateralRear: return QObject::tr("Lateral rear y_r");
    case Sensor::LongitudinalLeft: return QObject::tr("Longitudinal left u_L");
    case Sensor::LongitudinalRight: return QObject::tr("Longitudinal right u_R");
  }
  return {};
}

// Where each sensor sits (recording_kinematics.hpp), for the row's tooltip.
QString sensorPlace(Sensor s) {
  switch (s) {
    case Sensor::LateralFront:
      return QObject::tr("Lateral displacement of the sideframe point at s = +b/2 (leading side)");
    case Sensor::LateralRear:
      return QObject::tr("Lateral displacement of the sideframe point at s = −b/2");
    case Sensor::LongitudinalLeft:
      return QObject::tr("Longitudinal displacement of the left sideframe (x = +d)");
    case Sensor::LongitudinalRight:
      return QObject::tr("Longitudinal displacement of the right sideframe (x = −d)");
  }
  return {};
}

// The shortest decimal that reads back as the same double.
QString exact(double v) { return QString::number(v, 'g', QLocale::FloatingPointShortest); }

QLineEdit* numberEdit(const QString& objectName, const QString& tip) {
  auto* e = new QLineEdit;
  e->setObjectName(objectName);
  e->setFixedWidth(kNumberWidth);
  e->setAlignment(Qt::AlignRight);
  e->setToolTip(tip);
  return e;
}

// The field's number, or the reason it is none, prefixed by `where` (a profile key path). An
// empty field is 0, so that core judges it as it would a profile's 0 ("gain: must not be 0").
bool readNumber(const QLineEdit* e, const QString& where, double& out, QString* error) {
  const std::string text = e->text().trimmed().toStdString();
  if (text.empty()) {
    out = 0;
    return true;
  }
  if (auto why = parseNumberCell(text, out)) {
    if (error && error->isEmpty())
      *error = QStringLiteral("%1: %2").arg(where, QString::fromStdString(*why));
    return false;
  }
  return true;
}

QVariant refData(const ColumnRef& c) {
  return c.index > 0 ? QVariant(c.index) : QVariant(QString::fromStdString(c.name));
}
ColumnRef refOf(const QVariant& v) {
  ColumnRef c;
  if (v.typeId() == QMetaType::Int)
    c.index = v.toInt();
  else
    c.name = v.toString().toStdString();
  return c;
}

QString columnLabel(const FileColumns& f, int i) {  // 0-based
  if (i < f.names.size() && !f.names[i].isEmpty()) return f.names[i];
  return QObject::tr("column %1").arg(i + 1);
}

// Fills `combo` with the file's columns (after `extra` leading items) and selects `want`; a
// choice the file lacks is added, marked, so it stays visible and core can name it.
void fillColumns(QComboBox* combo, const FileColumns& f,
                 const QList<QPair<QString, QVariant>>& extra, const QVariant& want) {
  const QSignalBlocker block(combo);
  combo->clear();
  for (const auto& [text, data] : extra) combo->addItem(text, data);
  const bool named = !f.names.isEmpty();
  for (int i = 0; i < f.count; ++i) {
    if (named && i < f.names.size() && !f.names[i].isEmpty())
      combo->addItem(f.names[i], f.names[i]);
    else
      combo->addItem(QObject::tr("column %1").arg(i + 1), i + 1);
  }
  int at = combo->findData(want);
  if (at < 0 && want.isValid() &&
      !(want.typeId() == QMetaType::QString && want.toString().isEmpty())) {
    const QString text = want.typeId() == QMetaType::Int
                             ? QObject::tr("column %1 (missing)").arg(want.toInt())
                             : QObject::tr("%1 (missing)").arg(want.toString());
    combo->addItem(text, want);
    at = combo->count() - 1;
    combo->setItemData(at, QObject::tr("The file has no such column; choose one it has"),
                       Qt::ToolTipRole);
  }
  combo->setCurrentIndex(std::max(at, 0));
}

const QString kNoTime = QStringLiteral("\x01none");  // the time combo's "sample rate" item

}  // namespace

FileColumns FileColumns::of(const PreviewTable& table) {
  FileColumns f;
  f.count = table.layout.columns;
  if (table.layout.has_header)
    for (const std::string& n : table.layout.column_names) f.names << QString::fromStdString(n);
  f.count = std::max<int>(f.count, static_cast<int>(f.names.size()));
  return f;
}

// ---- raw ----------------------------------------------------------------------------------

RawMappingEditor::RawMappingEditor(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setHorizontalSpacing(8);
  grid->setVerticalSpacing(5);
  int row = 0;
  auto header = [](const QString& text) {
    auto* l = new QLabel(QStringLiteral("<b>%1</b>").arg(text));
    return l;
  };
  grid->addWidget(header(tr("Sensor")), row, 0);
  grid->addWidget(header(tr("Column")), row, 1);
  gainHeader_ = header(QString());
  grid->addWidget(gainHeader_, row, 2);
  grid->addWidget(header(tr("Offset")), row, 3);
  grid->addWidget(header(tr("Sign")), row, 4);
  ++row;
  for (Sensor s : kSensors) {
    Row& r = rows_[static_cast<std::size_t>(s)];
    const QString key = QString::fromUtf8(sensorKey(s).data());
    r.column = new QComboBox;
    r.column->setObjectName(key + QStringLiteral("_column"));
    r.column->setMinimumContentsLength(14);
    r.column->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    r.gain = numberEdit(key + QStringLiteral("_gain"),
                        tr("Length units per reading unit: displacement = sign × gain × "
                           "(reading − offset)"));
    r.offset = numberEdit(key + QStringLiteral("_offset"),
                          tr("The reading at the truck's centred position, in the reading's own "
                             "units (volts, counts)"));
    r.sign = new QComboBox;
    r.sign->setObjectName(key + QStringLiteral("_sign"));
    r.sign->addItem(QStringLiteral("+1"), 1.0);
    r.sign->addItem(QStringLiteral("−1"), -1.0);
    r.sign->setToolTip(tr("−1 for a transducer mounted the other way round"));
    auto* title = new QLabel(sensorTitle(s));
    title->setToolTip(sensorPlace(s));
    r.column->setToolTip(sensorPlace(s));
    grid->addWidget(title, row, 0);
    grid->addWidget(r.column, row, 1);
    grid->addWidget(r.gain, row, 2);
    grid->addWidget(r.offset, row, 3);
    grid->addWidget(r.sign, row, 4);
    connect(r.column, &QComboBox::currentIndexChanged, this, &RawMappingEditor::changed);
    connect(r.sign, &QComboBox::currentIndexChanged, this, &RawMappingEditor::changed);
    connect(r.gain, &QLineEdit::textChanged, this, &RawMappingEditor::changed);
    connect(r.offset, &QLineEdit::textChanged, this, &RawMappingEditor::changed);
    ++row;
  }
  grid->setRowMinimumHeight(row++, 6);

  lengthUnit_ = new QComboBox;
  lengthUnit_->setObjectName(QStringLiteral("profileLengthUnit"));
  lengthUnit_->addItems({"in", "mm", "cm", "m", "ft"});
  lengthUnit_->setToolTip(tr("The unit of gain × reading and of the two lengths"));
  grid->addWidget(new QLabel(tr("Length unit:")), row, 0);
  grid->addWidget(lengthUnit_, row, 1);
  ++row;
  spacing_ = numberEdit(QStringLiteral("profileSpacing"),
                        tr("b: the distance between the two lateral sensors' points along the "
                           "sideframe (thesis 2.3)"));
  spacingUnit_ = new QLabel;
  grid->addWidget(new QLabel(tr("Lateral sensor spacing b:")), row, 0);
  auto* spacingRow = new QHBoxLayout;
  spacingRow->addWidget(spacing_);
  spacingRow->addWidget(spacingUnit_);
  spacingRow->addStretch();
  grid->addLayout(spacingRow, row, 1, 1, 2);
  ++row;
  separation_ = numberEdit(QStringLiteral("profileSeparation"),
                           tr("2 d: the distance between the two sideframes"));
  separationUnit_ = new QLabel;
  grid->addWidget(new QLabel(tr("Sideframe separation 2d:")), row, 0);
  auto* separationRow = new QHBoxLayout;
  separationRow->addWidget(separation_);
  separationRow->addWidget(separationUnit_);
  separationRow->addStretch();
  grid->addLayout(separationRow, row, 1, 1, 2);
  ++row;

  timeColumn_ = new QComboBox;
  timeColumn_->setObjectName(QStringLiteral("profileTimeColumn"));
  timeColumn_->setMinimumContentsLength(10);
  timeColumn_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  timeUnit_ = new QComboBox;
  timeUnit_->setObjectName(QStringLiteral("profileTimeUnit"));
  timeUnit_->addItems({"s", "ms"});
  sampleRate_ = numberEdit(QStringLiteral("profileSampleRate"),
                           tr("Samples per second, for a file without a time column"));
  grid->addWidget(new QLabel(tr("Time column:")), row, 0);
  grid->addWidget(timeColumn_, row, 1);
  auto* timeRow = new QHBoxLayout;
  timeRow->addWidget(timeUnit_);
  timeRow->addStretch();
  grid->addLayout(timeRow, row, 2);
  ++row;
  grid->addWidget(new QLabel(tr("Sample rate (Hz):")), row, 0);
  grid->addWidget(sampleRate_, row, 1);
  ++row;
  grid->setColumnStretch(0, 0);
  grid->setColumnStretch(1, 1);
  grid->setRowStretch(row, 1);

  connect(lengthUnit_, &QComboBox::currentIndexChanged, this, [this] {
    updateUnitLabels();
    emit changed();
  });
  connect(spacing_, &QLineEdit::textChanged, this, &RawMappingEditor::changed);
  connect(separation_, &QLineEdit::textChanged, this, &RawMappingEditor::changed);
  connect(timeColumn_, &QComboBox::currentIndexChanged, this, [this] {
    updateTimeFields();
    emit changed();
  });
  connect(timeUnit_, &QComboBox::currentIndexChanged, this, &RawMappingEditor::changed);
  connect(sampleRate_, &QLineEdit::textChanged, this, &RawMappingEditor::changed);

  setProfile(ImportProfile{});
}

void RawMappingEditor::updateUnitLabels() {
  const QString u = lengthUnit_->currentText();
  gainHeader_->setText(tr("<b>Gain</b> (%1/reading)").arg(u));
  spacingUnit_->setText(u);
  separationUnit_->setText(u);
}

void RawMappingEditor::updateTimeFields() {
  const bool column = timeColumn_->currentData().toString() != kNoTime;
  timeUnit_->setEnabled(column);
  sampleRate_->setEnabled(!column);
}

void RawMappingEditor::setColumns(const FileColumns& columns) {
  columns_ = columns;
  const QVariant time = timeColumn_->currentData();
  fillColumns(timeColumn_, columns, {{tr("none: use a sample rate"), kNoTime}},
              time.isValid() ? time : QVariant(kNoTime));
  for (Row& r : rows_) fillColumns(r.column, columns, {}, r.column->currentData());
  updateTimeFields();
}

void RawMappingEditor::setProfile(const ImportProfile& p) {
  name_ = p.name;
  notes_ = p.notes;
  {
    const QSignalBlocker b1(lengthUnit_), b2(spacing_), b3(separation_), b4(timeUnit_),
        b5(sampleRate_);
    int u = lengthUnit_->findText(QString::fromStdString(p.length_unit));
    if (u < 0) {
      lengthUnit_->addItem(QString::fromStdString(p.length_unit));
      u = lengthUnit_->count() - 1;
    }
    lengthUnit_->setCurrentIndex(u);
    spacing_->setText(p.lateral_sensor_spacing > 0 ? exact(p.lateral_sensor_spacing) : QString());
    separation_->setText(p.sideframe_separation > 0 ? exact(p.sideframe_separation) : QString());
    timeUnit_->setCurrentIndex(
        std::max(0, timeUnit_->findText(QString::fromStdString(p.time_unit))));
    sampleRate_->setText(p.has_time_column || !(p.sample_rate > 0) ? QString()
                                                                   : exact(p.sample_rate));
    for (Sensor s : kSensors) {
      Row& r = rows_[static_cast<std::size_t>(s)];
      const SensorCalibration& c = p.sensor(s);
      const QSignalBlocker g(r.gain), o(r.offset), sg(r.sign);
      r.gain->setText(exact(c.gain));
      r.offset->setText(exact(c.offset));
      r.sign->setCurrentIndex(c.sign < 0 ? 1 : 0);
      fillColumns(r.column, columns_, {}, refData(c.column));
    }
    fillColumns(timeColumn_, columns_, {{tr("none: use a sample rate"), kNoTime}},
                p.has_time_column ? refData(p.time_column) : QVariant(kNoTime));
  }
  updateUnitLabels();
  updateTimeFields();
  emit changed();
}

void RawMappingEditor::guess(const FileColumns& columns, bool firstColumnIncreases) {
  columns_ = columns;
  ImportProfile p;
  p.name.clear();
  int time = -1;
  for (int i = 0; i < columns.names.size() && time < 0; ++i) {
    const QString n = columns.names[i].toLower();
    if (n == QLatin1String("t") || n.startsWith(QLatin1String("time")) ||
        n.startsWith(QLatin1String("t ")) || n.startsWith(QLatin1String("t[")) ||
        n.startsWith(QLatin1String("t_")))
      time = i;
  }
  if (time < 0 && firstColumnIncreases) time = 0;
  const bool named = !columns.names.isEmpty();
  auto ref = [&](int i) {
    ColumnRef c;
    if (named && i < columns.names.size() && !columns.names[i].isEmpty())
      c.name = columns.names[i].toStdString();
    else
      c.index = i + 1;
    return c;
  };
  p.has_time_column = time >= 0;
  if (time >= 0) p.time_column = ref(time);
  int next = 0;
  for (Sensor s : kSensors) {
    if (next == time) ++next;
    p.sensor(s).column = next < columns.count ? ref(next) : ColumnRef{};
    ++next;
  }
  setProfile(p);
}

ImportProfile RawMappingEditor::profile(QString* error) const {
  ImportProfile p;
  p.name = name_;
  p.notes = notes_;
  p.length_unit = lengthUnit_->currentText().toStdString();
  readNumber(spacing_, QStringLiteral("lateral_sensor_spacing"), p.lateral_sensor_spacing, error);
  readNumber(separation_, QStringLiteral("sideframe_separation"), p.sideframe_separation, error);
  const QVariant time = timeColumn_->currentData();
  p.has_time_column = time.toString() != kNoTime;
  if (p.has_time_column) {
    p.time_column = refOf(time);
    p.time_unit = timeUnit_->currentText().toStdString();
  } else {
    readNumber(sampleRate_, QStringLiteral("time: sample_rate_hz"), p.sample_rate, error);
  }
  for (Sensor s : kSensors) {
    const Row& r = rows_[static_cast<std::size_t>(s)];
    SensorCalibration& c = p.sensor(s);
    const QString where =
        QStringLiteral("sensors.%1: ").arg(QString::fromUtf8(sensorKey(s).data()));
    c.column = refOf(r.column->currentData());
    readNumber(r.gain, where + QStringLiteral("gain"), c.gain, error);
    readNumber(r.offset, where + QStringLiteral("offset"), c.offset, error);
    c.sign = r.sign->currentData().toDouble();
  }
  return p;
}

// ---- processed ----------------------------------------------------------------------------

ProcessedMappingEditor::ProcessedMappingEditor(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setVerticalSpacing(5);
  static const std::array<const char*, 4> kRoles{"t", "x", "yaw", "warp"};
  const std::array<QString, 4> titles{tr("Time t:"), tr("Lateral x (x_T):"), tr("Truck yaw (θ_T):"),
                                      tr("Warp (θ_w):")};
  for (int role = 0; role < 4; ++role) {
    auto* c = new QComboBox;
    c->setObjectName(
        QStringLiteral("processed_%1").arg(QLatin1String(kRoles[static_cast<std::size_t>(role)])));
    c->setMinimumContentsLength(12);
    c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combos_[static_cast<std::size_t>(role)] = c;
    grid->addWidget(new QLabel(titles[static_cast<std::size_t>(role)]), role, 0);
    grid->addWidget(c, role, 1);
    connect(c, &QComboBox::currentIndexChanged, this, [this, role] {
      if (role == TimeRole) sampleRate_->setEnabled(!hasTimeColumn());
      emit changed();
    });
  }
  sampleRate_ = numberEdit(QStringLiteral("processedSampleRate"),
                           tr("Samples per second, for a file without a time column"));
  grid->addWidget(new QLabel(tr("Sample rate (Hz):")), 4, 0);
  grid->addWidget(sampleRate_, 4, 1, Qt::AlignLeft);
  grid->setColumnStretch(2, 1);
  grid->setRowStretch(5, 1);
  connect(sampleRate_, &QLineEdit::textChanged, this, &ProcessedMappingEditor::changed);
}

void ProcessedMappingEditor::setColumns(const FileColumns& f) {
  std::array<int, 4> pick{-1, -1, -1, -1};
  if (!f.names.isEmpty()) {
    std::vector<std::string> names;
    for (const QString& n : f.names) names.push_back(n.toStdString());
    try {
      pick = detectProcessedColumns(names);
    } catch (const InputError&) {
      // A role named twice: leave the choice to the user (the reader would name the clash).
    }
  } else if (f.count == 3) {
    pick = {-1, 0, 1, 2};
  } else {
    for (int r = 0; r < 4 && r < f.count; ++r) pick[static_cast<std::size_t>(r)] = r;
  }
  for (int role = 0; role < 4; ++role) {
    QComboBox* c = combos_[static_cast<std::size_t>(role)];
    const QSignalBlocker block(c);
    c->clear();
    c->addItem(role == TimeRole ? tr("none: use a sample rate") : tr("none"), 0);
    for (int i = 0; i < f.count; ++i) c->addItem(columnLabel(f, i), i + 1);
    c->setCurrentIndex(pick[static_cast<std::size_t>(role)] + 1);
  }
  sampleRate_->setEnabled(!hasTimeColumn());
  emit changed();
}

bool ProcessedMappingEditor::hasTimeColumn() const {
  return combos_[TimeRole]->currentData().toInt() > 0;
}

std::array<ColumnRef, 4> ProcessedMappingEditor::columns() const {
  std::array<ColumnRef, 4> out{};
  for (std::size_t r = 0; r < 4; ++r) out[r].index = combos_[r]->currentData().toInt();
  return out;
}

double ProcessedMappingEditor::sampleRate(QString* error) const {
  if (hasTimeColumn()) return 0;
  if (sampleRate_->text().trimmed().isEmpty()) return 0;  // core says a rate is needed
  double v = 0;
  return readNumber(sampleRate_, tr("sample rate"), v, error) ? v : 0;
}

}  // namespace rrw::ui
