// File > Import Recording...: the file, its kind (detected or chosen), the import profile of a
// raw file (the "<stem>.profile.json" beside it is picked up), units of unit-less columns,
// whether bad lines are skipped (and counted), and a preview of the file's first lines.
#pragma once

#include <QDialog>

#include "recording_loader.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;

namespace rrw::ui {

class RecordingImportDialog : public QDialog {
  Q_OBJECT

 public:
  explicit RecordingImportDialog(const QString& path = {}, QWidget* parent = nullptr);
  // The path field loses focus as the dialog goes: it must not call back into it then.
  ~RecordingImportDialog() override;

  RecordingImportRequest request() const;
  void setPath(const QString& path);
  // The last profile used, offered for files without one beside them.
  void setFallbackProfile(const QString& profile) { fallbackProfile_ = profile; }

 private:
  void refreshPreview();
  void refreshKind();

  QLineEdit* path_ = nullptr;
  QComboBox* kind_ = nullptr;
  QLineEdit* profile_ = nullptr;
  QComboBox* lengthUnit_ = nullptr;
  QComboBox* angleUnit_ = nullptr;
  QDoubleSpinBox* sampleRate_ = nullptr;
  QCheckBox* skipBad_ = nullptr;
  QLabel* detected_ = nullptr;
  QPlainTextEdit* preview_ = nullptr;
  QString fallbackProfile_;
};

}  // namespace rrw::ui
