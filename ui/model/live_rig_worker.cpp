#include "model/live_rig_worker.hpp"

#include <QMetaObject>
#include <chrono>

namespace rrw::ui {

LiveRigWorker::LiveRigWorker(std::string setup, const Parameters& p, LiveSettings s,
                             std::shared_ptr<const LiveClock> clock, QObject* parent)
    : QObject(parent),
      clock_(clock ? std::move(clock) : std::make_shared<SteadyLiveClock>()),
      sim_(std::make_unique<LiveSimulation>(std::move(setup), p, s)) {
  staged_status_ = sim_->status();
  published_to_ = sim_->time();
}

LiveRigWorker::~LiveRigWorker() { stop(); }

void LiveRigWorker::start() {
  if (running_) return;
  running_ = true;
  thread_ = std::jthread([this](std::stop_token st) { loop(st); });
}

void LiveRigWorker::stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  wake_.notify_all();
  thread_.join();
  running_ = false;
  // What the last ticks produced, and intents posted while it was stopping, stay available.
  std::lock_guard lock(staging_mutex_);
  staged_status_ = sim_->status();
}

std::uint64_t LiveRigWorker::post(IntentAction action) { return intents_.post(std::move(action)); }

void LiveRigWorker::setSlowMotion(double factor) {
  slow_motion_ = std::clamp(factor, kMinSlowMotion, kMaxSlowMotion);
}

void LiveRigWorker::loop(std::stop_token stop) {
  LiveSimulation& sim = *sim_;
  double factor = slow_motion_;
  LivePacer pacer(factor);
  double wall = clock_->seconds();
  pacer.start(wall, sim.time());
  while (!stop.stop_requested()) {
    wall = clock_->seconds();
    if (const double f = slow_motion_; f != factor) {
      pacer.setSlowMotion(f, wall);
      factor = f;
    }
    // The sync point: everything the UI asked for since the last tick, then the time that is due.
    sim.enqueue(intents_.takeAll());
    sim.advance(std::max(0.0, pacer.target(wall, sim.time()) - sim.time()));
    publish(sim, pacer.droppedTime());
    // Sleep to the next tick; stop() wakes it at once.
    std::unique_lock lock(wake_mutex_);
    wake_.wait_for(lock, stop, std::chrono::duration<double>(kTick), [] { return false; });
  }
  // Intents that arrived during the last tick are applied now rather than lost.
  sim.enqueue(intents_.takeAll());
  sim.advance(0);
  publish(sim, pacer.droppedTime());
}

void LiveRigWorker::publish(const LiveSimulation& sim, double dropped) {
  // Copy out under the lock, emit outside it.
  std::vector<LiveSample> fresh = sim.samplesAfter(published_to_);
  LiveStatus status = sim.status();
  bool notify = false;
  {
    std::lock_guard lock(staging_mutex_);
    if (!fresh.empty()) published_to_ = fresh.back().t;
    staged_.insert(staged_.end(), fresh.begin(), fresh.end());
    // A UI that stops draining gets the latest history, not an ever-growing list.
    const std::size_t cap =
        static_cast<std::size_t>(sim.settings().history / sim.settings().sample_interval);
    if (staged_.size() > cap)
      staged_.erase(staged_.begin(), staged_.end() - static_cast<std::ptrdiff_t>(cap));
    staged_status_ = std::move(status);
    dropped_ = dropped;
    notify = !notified_;
    notified_ = true;
  }
  if (notify) QMetaObject::invokeMethod(this, &LiveRigWorker::dataReady, Qt::QueuedConnection);
}

LiveUpdate LiveRigWorker::take() {
  LiveUpdate u;
  std::lock_guard lock(staging_mutex_);
  u.samples.swap(staged_);
  u.status = staged_status_;
  u.dropped_time = dropped_;
  u.running = running_;
  notified_ = false;
  return u;
}

LiveStatus LiveRigWorker::peekStatus() const {
  std::lock_guard lock(staging_mutex_);
  return staged_status_;
}

}  // namespace rrw::ui
