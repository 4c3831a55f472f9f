#include "recording_import_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace rrw::ui {

namespace {
constexpr qint64 kPreviewBytes = 4096;  // a few lines; the whole file is read by the worker
constexpr int kPreviewLines = 14;

QString kindText(RecordingFileKind k) {
  switch (k) {
    case RecordingFileKind::Raw: return QObject::tr("raw four-channel (import profile)");
    case RecordingFileKind::Processed: return QObject::tr("processed (t, x, yaw, warp)");
    case RecordingFileKind::ThesisOutput: return QObject::tr("thesis output (LAT/YAW/WARP)");
    default: return QObject::tr("detect");
  }
}
}  // namespace

RecordingImportDialog::RecordingImportDialog(const QString& path, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("recordingImportDialog"));
  setWindowTitle(tr("Import Recording"));
  path_ = new QLineEdit;
  path_->setObjectName(QStringLiteral("recordingPath"));
  auto* browse = new QPushButton(tr("Browse..."));
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(browse);
  kind_ = new QComboBox;
  for (auto k : {RecordingFileKind::Auto, RecordingFileKind::Raw, RecordingFileKind::Processed,
                 RecordingFileKind::ThesisOutput})
    kind_->addItem(kindText(k), static_cast<int>(k));
  profile_ = new QLineEdit;
  profile_->setObjectName(QStringLiteral("recordingProfile"));
  profile_->setPlaceholderText(tr("needed for raw transducer files"));
  auto* browseProfile = new QPushButton(tr("Browse..."));
  auto* profileRow = new QHBoxLayout;
  profileRow->addWidget(profile_, 1);
  profileRow->addWidget(browseProfile);
  lengthUnit_ = new QComboBox;
  lengthUnit_->addItems({"ft", "in", "m", "mm", "cm"});
  angleUnit_ = new QComboBox;
  angleUnit_->addItems({"rad", "mrad", "deg"});
  sampleRate_ = new QDoubleSpinBox;
  sampleRate_->setRange(0, 1e6);
  sampleRate_->setDecimals(1);
  sampleRate_->setSuffix(tr(" Hz"));
  sampleRate_->setSpecialValueText(tr("time column"));
  skipBad_ = new QCheckBox(tr("Skip bad lines (they are counted and listed)"));
  detected_ = new QLabel;
  detected_->setWordWrap(true);
  preview_ = new QPlainTextEdit;
  preview_->setReadOnly(true);
  preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
  preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  preview_->setMinimumHeight(140);

  auto* form = new QFormLayout;
  form->addRow(tr("File:"), pathRow);
  form->addRow(tr("Kind:"), kind_);
  form->addRow(tr("Import profile:"), profileRow);
  form->addRow(tr("Unit-less x in:"), lengthUnit_);
  form->addRow(tr("Unit-less angles in:"), angleUnit_);
  form->addRow(tr("Sample rate:"), sampleRate_);
  form->addRow(QString(), skipBad_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(detected_);
  layout->addWidget(new QLabel(tr("First lines:")));
  layout->addWidget(preview_, 1);
  layout->addWidget(buttons);
  resize(620, 520);

  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, tr("Import recording"), path_->text(),
        tr("Recordings (*.csv *.txt *.dat *.tsv LAT* YAW* WARP*);;All files (*)"));
    if (!p.isEmpty()) setPath(p);
  });
  connect(browseProfile, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Import profile"), profile_->text(),
                                                   tr("Import profiles (*.json);;All files (*)"));
    if (!p.isEmpty()) profile_->setText(p);
  });
  connect(path_, &QLineEdit::editingFinished, this, &RecordingImportDialog::refreshPreview);
  connect(kind_, &QComboBox::currentIndexChanged, this, &RecordingImportDialog::refreshKind);
  connect(profile_, &QLineEdit::textChanged, this, &RecordingImportDialog::refreshKind);
  if (!path.isEmpty()) setPath(path);
}

RecordingImportDialog::~RecordingImportDialog() {
  path_->disconnect(this);
  profile_->disconnect(this);
  kind_->disconnect(this);
}

void RecordingImportDialog::setPath(const QString& path) {
  path_->setText(path);
  QString profile = siblingProfile(path);
  if (profile.isEmpty() && !fallbackProfile_.isEmpty() && QFileInfo::exists(fallbackProfile_)) {
    // Only a file that looks raw (no x/yaw/warp header) gets the last profile.
    QFile f(path);
    if (f.open(QIODevice::ReadOnly)) {
      const QString head = QString::fromUtf8(f.read(kPreviewBytes)).toLower();
      if (!head.contains(QLatin1String("yaw")) && !head.contains(QLatin1String("warp")))
        profile = fallbackProfile_;
    }
  }
  profile_->setText(profile);
  refreshPreview();
}

void RecordingImportDialog::refreshPreview() {
  QFile f(path_->text());
  if (!f.open(QIODevice::ReadOnly)) {
    preview_->setPlainText(tr("(cannot open %1)").arg(path_->text()));
  } else {
    const QStringList lines = QString::fromUtf8(f.read(kPreviewBytes)).split(QLatin1Char('\n'));
    preview_->setPlainText(lines.mid(0, kPreviewLines).join(QLatin1Char('\n')));
  }
  refreshKind();
}

void RecordingImportDialog::refreshKind() {
  const RecordingImportRequest r = request();
  const QFileInfo info(r.path);
  detected_->setText(
      tr("Reads as: <b>%1</b>%2")
          .arg(kindText(resolvedKind(r)),
               info.exists() ? tr(", %1 MB").arg(static_cast<double>(info.size()) / 1e6, 0, 'f', 2)
                             : QString()));
  profile_->setEnabled(resolvedKind(r) != RecordingFileKind::ThesisOutput);
}

RecordingImportRequest RecordingImportDialog::request() const {
  RecordingImportRequest r;
  r.path = path_->text().trimmed();
  r.kind = static_cast<RecordingFileKind>(kind_->currentData().toInt());
  r.profilePath = profile_->text().trimmed();
  if (r.kind == RecordingFileKind::Processed || r.kind == RecordingFileKind::ThesisOutput)
    r.profilePath.clear();
  r.skipBadLines = skipBad_->isChecked();
  r.lengthUnit = lengthUnit_->currentText();
  r.angleUnit = angleUnit_->currentText();
  r.sampleRate = sampleRate_->value();
  return r;
}

}  // namespace rrw::ui
