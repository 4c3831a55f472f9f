// The import dialog's column mappings, edited against the columns of the file being previewed:
//  * RawMappingEditor: a raw four-channel recording's import profile (recording_profile.hpp):
//    for each of the four sensors its column, gain, offset and sign; the lateral sensors'
//    spacing b and the sideframe separation 2 d with their length unit; the time column and its
//    unit, or a sample rate.
//  * ProcessedMappingEditor: which column is t, x, yaw and warp of a processed file.
// Numbers are plain text fields holding the shortest exact decimal (a profile saved and read
// back is the same profile); what they mean is checked by core, whose message the dialog shows.
#pragma once

#include <QStringList>
#include <QWidget>
#include <array>
#include <optional>

#include "rrw/recording_profile.hpp"

class QComboBox;
class QLabel;
class QLineEdit;

namespace rrw::ui {

struct PreviewTable;

// The column choices a file offers: its header names, or "column N" without a header.
struct FileColumns {
  QStringList names;  // header cells (may be fewer than count), empty without a header
  int count = 0;
  static FileColumns of(const PreviewTable& table);
};

class RawMappingEditor : public QWidget {
  Q_OBJECT

 public:
  explicit RawMappingEditor(QWidget* parent = nullptr);

  // Offers the file's columns; the current choices are kept (a name the file lacks stays
  // chosen, marked, so core names what is missing).
  void setColumns(const FileColumns& columns);
  // Shows `p` (name and notes are carried along unedited).
  void setProfile(const ImportProfile& p);
  // A first guess for a file without a profile: a column named like a time, else none (a sample
  // rate), then the next four columns in order; gain 1, offset 0, sign +1, lengths to fill in.
  void guess(const FileColumns& columns, bool firstColumnIncreases);
  // The profile as edited, or the first field that is not a number ("sensors.lateral_front:
  // gain: 'x' is not a number").
  ImportProfile profile(QString* error = nullptr) const;
  void setName(const std::string& name) { name_ = name; }

  QComboBox* sensorColumn(Sensor s) const { return rows_[static_cast<std::size_t>(s)].column; }
  QLineEdit* sensorGain(Sensor s) const { return rows_[static_cast<std::size_t>(s)].gain; }
  QLineEdit* sensorOffset(Sensor s) const { return rows_[static_cast<std::size_t>(s)].offset; }
  QComboBox* sensorSign(Sensor s) const { return rows_[static_cast<std::size_t>(s)].sign; }
  QComboBox* timeColumn() const { return timeColumn_; }
  QComboBox* timeUnit() const { return timeUnit_; }
  QLineEdit* sampleRate() const { return sampleRate_; }
  QComboBox* lengthUnit() const { return lengthUnit_; }
  QLineEdit* spacing() const { return spacing_; }
  QLineEdit* separation() const { return separation_; }

 signals:
  void changed();

 private:
  struct Row {
    QComboBox* column = nullptr;
    QLineEdit* gain = nullptr;
    QLineEdit* offset = nullptr;
    QComboBox* sign = nullptr;
  };
  void updateUnitLabels();
  void updateTimeFields();

  std::array<Row, 4> rows_{};
  QComboBox* timeColumn_ = nullptr;
  QComboBox* timeUnit_ = nullptr;
  QLineEdit* sampleRate_ = nullptr;
  QComboBox* lengthUnit_ = nullptr;
  QLineEdit* spacing_ = nullptr;
  QLineEdit* separation_ = nullptr;
  QLabel* gainHeader_ = nullptr;
  QLabel* spacingUnit_ = nullptr;
  QLabel* separationUnit_ = nullptr;
  std::string name_, notes_;
  FileColumns columns_;
};

class ProcessedMappingEditor : public QWidget {
  Q_OBJECT

 public:
  explicit ProcessedMappingEditor(QWidget* parent = nullptr);

  // Offers the file's columns and chooses as the reader would: by header name, or t, x, yaw,
  // warp in order without a header (x, yaw, warp and a sample rate for three columns).
  void setColumns(const FileColumns& columns);
  // t, x, yaw, warp as 1-based positions (unset: none).
  std::array<ColumnRef, 4> columns() const;
  // The roles, in the order of columns() and of the combo boxes.
  enum Role { TimeRole = 0, XRole, YawRole, WarpRole, RoleCount };
  QComboBox* column(int role) const { return combos_[static_cast<std::size_t>(role)]; }
  // Hz when there is no time column, or the reason it is not a number; 0 with a time column.
  double sampleRate(QString* error = nullptr) const;

 signals:
  void changed();

 private:
  bool hasTimeColumn() const;

  std::array<QComboBox*, RoleCount> combos_{};
  QLineEdit* sampleRate_ = nullptr;
};

}  // namespace rrw::ui
