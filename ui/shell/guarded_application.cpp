#include "shell/guarded_application.hpp"

#include <QMessageBox>
#include <QTimer>
#include <cstdio>
#include <exception>
#include <new>

namespace rrw::ui {

GuardedApplication::GuardedApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool GuardedApplication::notify(QObject* receiver, QEvent* event) {
  try {
    return QApplication::notify(receiver, event);
  } catch (const std::bad_alloc&) {
    report(tr("out of memory"));
  } catch (const std::exception& e) {
    report(QString::fromLocal8Bit(e.what()));
  } catch (...) {
    report(tr("an unknown exception"));
  }
  return false;
}

void GuardedApplication::report(const QString& what) {
  ++caught_;
  std::fprintf(stderr, "rollerrig: internal error, the action was abandoned: %s\n",
               qPrintable(what));
  if (reporter_) {
    reporter_(what);
    return;
  }
  // Not from inside the event that threw: a modal box there would nest an event loop in it.
  QTimer::singleShot(0, this, [what] {
    QMessageBox::critical(nullptr, tr("Roller Rig Workbench"),
                          tr("An internal error stopped the last action:\n\n%1\n\nYour work is "
                             "kept; save it, and please report what you were doing.")
                              .arg(what));
  });
}

}  // namespace rrw::ui
