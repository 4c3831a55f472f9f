#include "run_worker.hpp"

#include <chrono>

#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace rrw::ui {

void RunWorker::lowerPriority() {
#ifdef __linux__
  // On Linux a nice value is per thread. QThread::setPriority maps to SCHED_OTHER priorities,
  // which are all 0 there, so it cannot make the GUI thread win a busy core; this can.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
}

void RunWorker::execute(const RunRequest& request) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  auto sink = [&](const Sample& s) {
    if (request.pace > 0) {
      // The worker paces itself against wall time; the UI never drives stepping.
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(s.t / request.pace));
      if (Clock::now() < due && !buffer_.sleepUntil(due)) return false;
    }
    switch (buffer_.push(s)) {
      case StagingBuffer::Push::Cancelled: return false;
      case StagingBuffer::Push::StoredFirst: emit dataAvailable(); return true;
      case StagingBuffer::Push::Stored: return true;
    }
    return true;
  };
  try {
    const bool completed = runModel(request, sink);
    emit finished(request.id, completed ? RunOutcome::Completed : RunOutcome::Cancelled, {});
  } catch (const std::exception& e) {
    emit finished(request.id, RunOutcome::Failed, QString::fromUtf8(e.what()));
  }
}

}  // namespace rrw::ui
