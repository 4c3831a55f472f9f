// "Compare with...": a table of the parameters that differ between the current set and another.
#pragma once

#include <QDialog>

#include "rrw/parameters.hpp"

namespace rrw::ui {

class CompareDialog : public QDialog {
  Q_OBJECT

 public:
  CompareDialog(const ParameterSet& ours, const ParameterSet& theirs, const QString& theirName,
                UnitSystem units, QWidget* parent = nullptr);
  int differenceCount() const { return count_; }

 private:
  int count_ = 0;
};

}  // namespace rrw::ui
