// Work off the GUI thread: each job runs on its own QThread and hands its result back to the
// GUI thread by a queued call, so the window never waits on a file or a fit. The owner's
// destructor joins whatever still runs (jobs must watch a cancel flag to end promptly), and a
// result that arrives after its owner is gone is dropped with the owner's queued events.
#pragma once

#include <QMetaObject>
#include <QObject>
#include <QThread>
#include <functional>
#include <list>
#include <memory>

namespace rrw::ui {

class BackgroundJobs : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  ~BackgroundJobs() override;

  // Runs `work` on a new thread, then `done(result)` on this object's (the GUI) thread.
  template <class Result>
  void run(std::function<Result()> work, std::function<void(Result)> done) {
    auto result = std::make_shared<Result>();
    QThread* thread = QThread::create([work = std::move(work), result] { *result = work(); });
    connect(thread, &QThread::finished, this, [this, thread, result, done = std::move(done)] {
      threads_.remove(thread);
      thread->deleteLater();
      done(std::move(*result));
    });
    threads_.push_back(thread);
    thread->start();
  }
  // Posts `f` to this object's thread (for progress reports from inside a job).
  void post(std::function<void()> f) {
    QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection);
  }
  bool busy() const { return !threads_.empty(); }

 private:
  std::list<QThread*> threads_;
};

}  // namespace rrw::ui
