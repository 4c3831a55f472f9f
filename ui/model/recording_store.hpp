// The imported recordings, the one store of record for them: name, file, samples, colour,
// visibility, time shift, detected release and the speed the header names. Lives on the GUI
// thread. The Recordings dock (its tools: shift, align, residual, fit) and the run list (rows
// beside the runs: show/hide, rename, delete, export) both change it through these setters and
// both follow it through the signals, so hiding or deleting in one shows in the other.
#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "rrw/recording_data.hpp"

namespace rrw::ui {

struct RecordingEntry {
  int id = 0;
  QString name;
  QString path;
  std::shared_ptr<const Recording> data;
  QColor colour;
  bool visible = true;
  double shift = 0;  // s: drawn at t + shift on the simulation's clock
  std::optional<double> release;  // s, on the recording's clock, if detected
  std::optional<double> speed;  // m/s, from the header
};

// Recordings get dark, saturated colours that no run (Tableau 10), table point or the
// critical-speed red uses, so a measured trace never reads as a simulated one.
QColor recordingColour(int index);

class RecordingStore : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  // Assigns the id and (if invalid) a colour and (if empty) a name; returns the id.
  int add(RecordingEntry entry);
  const RecordingEntry* find(int id) const;
  const std::vector<RecordingEntry>& recordings() const { return entries_; }

  void setName(int id, const QString& name);  // an empty name is refused
  void setVisible(int id, bool visible);
  void setShift(int id, double shift);
  void remove(int id);

 signals:
  void recordingAdded(int id);
  void recordingChanged(int id);  // name or visibility
  void shiftChanged(int id);
  void recordingRemoved(int id);  // after it left the store

 private:
  RecordingEntry* findMutable(int id);

  std::vector<RecordingEntry> entries_;
  int nextId_ = 1;
};

}  // namespace rrw::ui
