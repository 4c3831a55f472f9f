// The parameter set being edited: its values, the file it came from, and the undo history.
// Every change goes through the QUndoStack, so "modified" is simply "not at the clean index".
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "rrw/parameters.hpp"

namespace rrw::ui {

class ParameterDocument : public QObject {
  Q_OBJECT

 public:
  explicit ParameterDocument(ParameterSet set, QObject* parent = nullptr);
  ~ParameterDocument() override;

  const ParameterSet& set() const { return set_; }
  const Parameters& values() const { return set_.values; }
  double value(const ParameterInfo& info) const { return set_.values.*info.member; }
  QString filePath() const { return path_; }
  // The file name, or the set's name for an unsaved set.
  QString displayName() const;
  bool isModified() const { return !undo_.isClean(); }
  QUndoStack* undoStack() { return &undo_; }

  // Undoable edit of one value (SI). Edits with the same nonzero `gesture` and key merge into one
  // undo step (a slider drag is one gesture). Returns false, changing nothing, when core rejects
  // the value.
  bool setValue(const ParameterInfo& info, double value_si, int gesture = 0);
  // Undoable replacement of the whole set (a preset, a recovered autosave).
  void replaceSet(const ParameterSet& set, const QString& description);

  // Opens `path`; clears the undo history. Throws InputError with core's message.
  void load(const QString& path);
  // Saves atomically in `units`; marks the document clean. Throws InputError.
  void saveAs(const QString& path, UnitSystem units);
  // A fresh, unnamed document holding `set` (File > New, or a preset opened as a new set).
  void reset(const ParameterSet& set);
  // Back to the last saved (or opened) state, as one undoable step.
  void revert();

  // Used by the undo commands only.
  void applyValue(const ParameterInfo& info, double value_si);
  void applySet(const ParameterSet& set);

 signals:
  // `key` is the parameter that changed, or empty when the whole set did.
  void changed(const QString& key);
  void filePathChanged(const QString& path);
  void modifiedChanged(bool modified);

 private:
  ParameterSet set_;
  ParameterSet saved_;
  QString path_;
  QUndoStack undo_;
};

}  // namespace rrw::ui
