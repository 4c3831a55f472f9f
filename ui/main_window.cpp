#include "main_window.hpp"

#include <QLabel>

namespace rrw::ui {

MainWindow::MainWindow(ParameterSet set, QWidget* parent)
    : QMainWindow(parent), set_(std::move(set)) {
  auto* label = new QLabel(tr("Parameter set: %1").arg(QString::fromStdString(set_.name)), this);
  label->setAlignment(Qt::AlignCenter);
  setCentralWidget(label);
  resize(1280, 800);
  updateTitle();
}

void MainWindow::updateTitle() {
  setWindowTitle(tr("%1 - Roller Rig Workbench").arg(QString::fromStdString(set_.name)));
}

}  // namespace rrw::ui
