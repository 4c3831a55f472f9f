// The run list's data: every queued, running and finished run with its name, parameter set,
// model, speed, colour, visibility and samples. Lives on the GUI thread.
//
// Samples are handed out as immutable snapshots (std::shared_ptr<const TimeHistory>), so another
// view (the 3D animation, a playback cursor) can hold a run while the list changes. A finished run
// has one snapshot for good; a running run's snapshot is a copy made on request and kept until the
// next chunk arrives.
#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "run_request.hpp"

namespace rrw::ui {

enum class RunStatus { Queued, Running, Completed, Cancelled, Failed };
QString statusName(RunStatus s);

struct RunRecord {
  RunRequest request;
  QColor colour;
  bool visible = true;
  RunStatus status = RunStatus::Queued;
  QString message;  // why it failed
  TimeHistory samples;
  mutable std::shared_ptr<const TimeHistory> snapshot;  // cache; reset when samples grow

  int id() const { return request.id; }
};

class RunStore : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;

  // Assigns the id, a colour and (if empty) a name; returns the id.
  int add(RunRequest request);
  const RunRecord* find(int id) const;
  const std::vector<RunRecord>& runs() const { return runs_; }

  std::shared_ptr<const TimeHistory> snapshot(int id) const;

  void setName(int id, const QString& name);
  void setVisible(int id, bool visible);
  void remove(int id);

  // Used by the run controller.
  void setStatus(int id, RunStatus status, const QString& message = {});
  void append(int id, const TimeHistory& chunk);
  // Room for a run's samples up front: growing a vector of a million samples by doubling stalls
  // the GUI thread on each copy.
  void reserve(int id, std::size_t samples);

 signals:
  void runAdded(int id);
  void runChanged(int id);  // name, visibility or status
  void runRemoved(int id);
  void samplesAppended(int id, const rrw::TimeHistory& chunk);

 private:
  RunRecord* findMutable(int id);

  std::vector<RunRecord> runs_;
  int nextId_ = 1;
};

}  // namespace rrw::ui
