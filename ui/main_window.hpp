// The workbench's main window.
#pragma once

#include <QMainWindow>

#include "rrw/parameters.hpp"

namespace rrw::ui {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(ParameterSet set, QWidget* parent = nullptr);

  const ParameterSet& parameterSet() const { return set_; }

 private:
  void updateTitle();

  ParameterSet set_;
};

}  // namespace rrw::ui
