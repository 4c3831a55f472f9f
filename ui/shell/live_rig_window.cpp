#include "shell/live_rig_window.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QMenu>
#include <QMenuBar>
#include <QPointer>
#include <QShortcut>
#include <QVBoxLayout>

#include "shell/main_window.hpp"

namespace rrw::ui {

LiveRigWindow::LiveRigWindow(LiveRigPanel::Options options, QWidget* parent)
    : QWidget(parent, Qt::Window) {
  setWindowTitle(tr("Live Rig \u2014 Roller Rig Workbench"));
  setObjectName(QStringLiteral("liveRigWindow"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  panel_ = new LiveRigPanel(std::move(options));
  layout->addWidget(panel_);
  auto* full = new QShortcut(QKeySequence(Qt::Key_F11), this);
  connect(full, &QShortcut::activated, this,
          [this] { isFullScreen() ? showNormal() : showFullScreen(); });
  resize(1280, 800);
}

void LiveRigWindow::closeEvent(QCloseEvent* event) {
  panel_->stop();
  event->accept();
}

QAction* attachLiveRig(MainWindow& window) {
  QMenu* run = nullptr;
  for (QAction* a : window.menuBar()->actions())
    if (a->menu() && a->text().remove(QLatin1Char('&')) == QObject::tr("Run")) run = a->menu();
  if (!run) run = window.menuBar()->addMenu(QObject::tr("&Run"));
  run->addSeparator();
  auto* act = run->addAction(QObject::tr("&Live Rig..."));
  act->setShortcut(QKeySequence(Qt::Key_F9));
  act->setObjectName(QStringLiteral("liveRigAction"));
  act->setToolTip(QObject::tr("Drive the nonlinear model like the roller rig, with a guided demo"));
  QObject::connect(act, &QAction::triggered, &window, [&window] {
    LiveRigWindow* w = liveRigWindow(window);
    if (!w) {
      LiveRigPanel::Options o;
      o.units = window.units();
      w = new LiveRigWindow(o, &window);
    }
    w->show();
    w->raise();
    w->activateWindow();
  });
  return act;
}

LiveRigWindow* liveRigWindow(MainWindow& window) {
  return window.findChild<LiveRigWindow*>(QStringLiteral("liveRigWindow"),
                                          Qt::FindDirectChildrenOnly);
}

}  // namespace rrw::ui
