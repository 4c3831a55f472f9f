// The workbench's QApplication, with a last-chance handler: an exception that escapes an event
// handler or a slot stops here, the last frame it can be caught in, is reported (stderr and a
// message box) and dropped, so the event loop, the open document and its autosave live on.
// Every handler should still catch what it can: Qt leaves the state of the frames an exception
// crossed unspecified, so this is the net under them, not a way to handle errors.
#pragma once

#include <QApplication>
#include <QString>
#include <functional>

namespace rrw::ui {

class GuardedApplication : public QApplication {
 public:
  GuardedApplication(int& argc, char** argv);

  bool notify(QObject* receiver, QEvent* event) override;

  // How an escaped exception is reported; the default prints it to stderr and shows a message
  // box once the event that threw is over. Tests put their own.
  using Reporter = std::function<void(const QString& what)>;
  void setReporter(Reporter reporter) { reporter_ = std::move(reporter); }
  int exceptionsCaught() const { return caught_; }

 private:
  void report(const QString& what);

  Reporter reporter_;
  int caught_ = 0;
};

}  // namespace rrw::ui
