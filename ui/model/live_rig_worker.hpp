// The live rig's simulation thread. It owns the LiveSimulation and runs it continuously, paced
// to the wall clock times the slow-motion factor (LivePacer); the UI posts intents (thread-safe
// queue) and drains what the thread produced (new samples and the latest status) from a staging
// area behind one short lock. A queued dataReady() is emitted only when the staging area goes from
// empty to filled, so the UI coalesces its redraws. Widgets never touch the simulation.
#pragma once

#include <QObject>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "rrw/live_clock.hpp"
#include "rrw/live_simulation.hpp"

namespace rrw::ui {

struct LiveUpdate {
  std::vector<LiveSample> samples;  // new since the last take, in time order
  LiveStatus status;  // as of the last sample
  bool running = false;
  double dropped_time = 0;  // simulated s given up because the thread fell behind
};

class LiveRigWorker : public QObject {
  Q_OBJECT

 public:
  // Throws InputError when the setup cannot be simulated. `clock` defaults to the steady clock.
  LiveRigWorker(std::string setup, const Parameters& p, LiveSettings s = {},
                std::shared_ptr<const LiveClock> clock = nullptr, QObject* parent = nullptr);
  ~LiveRigWorker() override;

  void start();  // no-op when running; continues from where the rig stopped
  void stop();  // joins the thread; the state is kept
  bool isRunning() const { return running_; }

  // Thread-safe. Returns the intent's sequence number.
  std::uint64_t post(IntentAction action);
  void setSlowMotion(double factor);
  double slowMotion() const { return slow_motion_; }

  LiveUpdate take();
  // The status without taking samples (for a paused rig and tests).
  LiveStatus peekStatus() const;

  // Wall seconds between the thread's sync points.
  static constexpr double kTick = 1.0 / 120;

 signals:
  void dataReady();

 private:
  void loop(std::stop_token stop);
  void publish(const LiveSimulation& sim, double dropped);

  std::shared_ptr<const LiveClock> clock_;
  std::unique_ptr<LiveSimulation> sim_;  // touched by the thread while running, else by stop()/peek
  IntentQueue intents_;
  std::atomic<double> slow_motion_{1.0};
  std::atomic<bool> running_{false};
  std::jthread thread_;
  std::mutex wake_mutex_;
  std::condition_variable_any wake_;

  mutable std::mutex staging_mutex_;
  std::vector<LiveSample> staged_;
  LiveStatus staged_status_;
  double published_to_ = -1;  // time of the last sample staged
  double dropped_ = 0;
  bool notified_ = false;
};

}  // namespace rrw::ui
