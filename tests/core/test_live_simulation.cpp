// The live rig's engine: intents applied once and in order, the motor ramp, pacing against an
// injected clock, the classification of the recent motion, and the model's own verdict on a kick
// below and above the nonlinear hunting speed.
//
// Speeds for the thesis truck (vt-1989, K_theta 350, K_w 455.2 lbf ft/rad) on the contact table,
// taken from the model itself (docs/nonlinear-model.md, `validate --geometry table`): its
// flange-contact hunting speed is 38 ft/s and its flange-free small-amplitude band 26-37 ft/s;
// the linear critical speed is 41.17 ft/s. 20 ft/s lies below the band, 40 ft/s above the
// hunting speed and below the linear critical speed (so the centred truck is stable there until
// kicked: thesis 4.3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>

#include "rrw/live_clock.hpp"
#include "rrw/live_simulation.hpp"
#include "rrw/presets.hpp"

namespace rrw {
namespace {

constexpr double ft = kMetresPerFoot;

LiveSimulation thesisRig(double speed_ft_s) {
  LiveSettings s;
  s.initial_speed = speed_ft_s * ft;
  const ParameterSet p = thesisParameterSet();
  return LiveSimulation(p.name, p.values, s);
}

Parameters presetValues(std::string_view name) { return findPreset(name)->values; }

TEST(IntentQueue, NumbersIntentsInPostingOrderAcrossThreads) {
  IntentQueue q;
  std::vector<std::jthread> producers;
  for (int k = 0; k < 4; ++k)
    producers.emplace_back([&q, k] {
      for (int i = 0; i < 250; ++i) q.post(SetSpeedTarget{(k * 250 + i) * 0.01});
    });
  producers.clear();  // join
  const auto all = q.takeAll();
  ASSERT_EQ(all.size(), 1000u);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].sequence, i + 1);
  EXPECT_TRUE(q.takeAll().empty());
  EXPECT_EQ(q.lastPosted(), 1000u);
}

TEST(LiveSimulation, AppliesEachIntentOnceInSequenceOrder) {
  LiveSimulation sim = thesisRig(20);
  IntentQueue q;
  q.post(SetSpeedTarget{25 * ft});
  q.post(Kick{KickKind::Displacement, 1e-3});
  q.post(SetSpeedTarget{30 * ft});
  auto batch = q.takeAll();
  // Delivered out of order and twice over: still applied once each, by sequence.
  std::vector<Intent> shuffled{batch[2], batch[0], batch[1], batch[0], batch[2]};
  sim.enqueue(shuffled);
  sim.enqueue(batch);
  const State before = sim.state();
  sim.advance(0);  // a sync point with no time
  ASSERT_EQ(sim.appliedLog().size(), 3u);
  EXPECT_EQ(sim.appliedLog()[0].sequence, 1u);
  EXPECT_EQ(sim.appliedLog()[1].sequence, 2u);
  EXPECT_EQ(sim.appliedLog()[2].sequence, 3u);
  EXPECT_DOUBLE_EQ(sim.speedTarget(), 30 * ft);  // the later target wins
  EXPECT_DOUBLE_EQ(sim.state()[kX] - before[kX], 1e-3);  // the kick once, not twice
  // Re-delivering an applied intent later changes nothing.
  sim.enqueue(batch[1]);
  sim.advance(0);
  EXPECT_EQ(sim.status().applied_count, 3u);
  EXPECT_EQ(sim.status().last_applied, 3u);
  EXPECT_DOUBLE_EQ(sim.state()[kX] - before[kX], 1e-3);
}

TEST(LiveSimulation, IntentsWaitForTheSyncPoint) {
  LiveSimulation sim = thesisRig(20);
  sim.advance(0.1);
  sim.enqueue(Intent{1, Kick{KickKind::Velocity, 0.01}});
  EXPECT_EQ(sim.state()[kXDot], 0.0);  // not before advance()
  const double t = sim.time();
  sim.advance(0.0);
  EXPECT_EQ(sim.state()[kXDot], 0.01);
  EXPECT_DOUBLE_EQ(sim.appliedLog().back().t, t);
}

TEST(LiveSimulation, MotorRampsAtTheSetAcceleration) {
  LiveSimulation sim = thesisRig(20);
  const double a = sim.settings().acceleration;
  sim.enqueue(Intent{1, SetSpeedTarget{30 * ft}});
  sim.advance(1.0);
  // 1 s at 2 ft/s^2: 22 ft/s, not 30 (a ramp, not a step).
  EXPECT_NEAR(sim.speed(), 20 * ft + a * 1.0, 1e-9);
  EXPECT_NEAR(sim.speed() / ft, 22.0, 1e-9);
  // Every sample's speed change is at most a h.
  const auto& h = sim.history();
  for (std::size_t i = 1; i < h.size(); ++i)
    EXPECT_LE(std::abs(h[i].speed - h[i - 1].speed), a * sim.settings().sample_interval + 1e-12);
  sim.advance(5.0);  // 10 ft/s takes 5 s: reached and held
  EXPECT_NEAR(sim.speed() / ft, 30.0, 1e-9);
  sim.enqueue(Intent{2, SetSpeedTarget{1e6}});  // clamped to the rig's range
  sim.advance(0);
  EXPECT_DOUBLE_EQ(sim.speedTarget(), sim.settings().max_speed);
}

TEST(LiveSimulation, ManySmallAdvancesEqualOneLargeOne) {
  LiveSimulation a = thesisRig(30), b = thesisRig(30);
  a.enqueue(Intent{1, Kick{KickKind::Displacement, 2e-3}});
  b.enqueue(Intent{1, Kick{KickKind::Displacement, 2e-3}});
  a.advance(1.0);
  for (int i = 0; i < 300; ++i) b.advance(1.0 / 300);
  EXPECT_NEAR(a.time(), 1.0, 1e-9);
  EXPECT_NEAR(b.time(), a.time(), 1e-9);
  EXPECT_EQ(a.history().size(), b.history().size());
  EXPECT_LT((a.state() - b.state()).norm(), 1e-12);
}

TEST(LiveSimulation, CentredTruckStaysCentredAndStable) {
  LiveSimulation sim = thesisRig(40);
  sim.advance(3.0);
  EXPECT_EQ(sim.state().norm(), 0.0);  // the symmetric equilibrium
  EXPECT_EQ(sim.classify().cls, LiveClass::Stable);
  EXPECT_FALSE(sim.classify().decaying);
}

// Kicked by 3 mm (about the thesis's 0.011 ft initial condition) and watched for 12 s.
LiveClassification kickAndWatch(double speed_ft_s, std::string_view preset = "vt-1989") {
  LiveSettings s;
  s.initial_speed = speed_ft_s * ft;
  LiveSimulation sim(std::string(preset), presetValues(preset), s);
  sim.advance(0.5);
  sim.enqueue(Intent{1, Kick{KickKind::Displacement, 3e-3}});
  sim.advance(12.0);
  return sim.classify();
}

TEST(LiveSimulation, KickBelowTheHuntingSpeedDecays) {
  const LiveClassification c = kickAndWatch(20);
  EXPECT_EQ(c.cls, LiveClass::Stable);
  EXPECT_TRUE(c.decaying);
  EXPECT_LT(c.amplitude, 0.1 * 3e-3);  // down by more than 10x in 12 s
}

TEST(LiveSimulation, KickAboveTheHuntingSpeedReachesFlangeContact) {
  const LiveClassification c = kickAndWatch(40);
  EXPECT_EQ(c.cls, LiveClass::FlangeContact);
  // The flange-contact limit cycle: its amplitude is the flange clearance plus the flange's
  // climb (over 0.137 in = 3.48 mm is the table's jump), and flange contact raises the frequency
  // above the linear hunting frequency at 40 ft/s (docs/nonlinear-model.md).
  EXPECT_GT(c.amplitude, 3.0e-3);
  EXPECT_LT(c.amplitude, 4.5e-3);
  EXPECT_GT(c.frequency, 20.0);
}

TEST(LiveSimulation, WarpStiffnessDecidesFlangeContactAtOneSpeed) {
  // 37 ft/s: above the one-bar setup's hunting speed, below the three-bar one's (Table 4: 33 and
  // 41 ft/s measured).
  EXPECT_EQ(kickAndWatch(37, "vt-1989-yaw350-warp227.6").cls, LiveClass::FlangeContact);
  EXPECT_NE(kickAndWatch(37, "vt-1989-yaw350-warp682.8").cls, LiveClass::FlangeContact);
}

TEST(LiveSimulation, SurvivesASetupChangeMidRun) {
  LiveSimulation sim = thesisRig(37);
  sim.enqueue(Intent{1, Kick{KickKind::Displacement, 3e-3}});
  sim.advance(2.0);
  const State mid = sim.state();
  const double t = sim.time();
  sim.enqueue(
      Intent{2, ChangeSetup{"vt-1989-yaw350-warp227.6", presetValues("vt-1989-yaw350-warp227.6")}});
  sim.advance(0);
  // Bolting bars on changes the parameters, not where the truck is.
  EXPECT_EQ(sim.state(), mid);
  EXPECT_EQ(sim.time(), t);
  EXPECT_EQ(sim.setupName(), "vt-1989-yaw350-warp227.6");
  EXPECT_NEAR(*sim.status().linear_critical_speed / ft, 34.40, 0.01);  // Table 8 LINMOD: 34
  sim.advance(10.0);
  EXPECT_TRUE(sim.state().allFinite());
  EXPECT_FALSE(sim.derailed());
  EXPECT_EQ(sim.classify().cls, LiveClass::FlangeContact);
  // A bad setup is refused and the running one kept.
  Parameters bad = sim.parameters();
  bad.wheelset_mass = -1;
  sim.enqueue(Intent{3, ChangeSetup{"bad", bad}});
  sim.advance(0.1);
  EXPECT_EQ(sim.setupName(), "vt-1989-yaw350-warp227.6");
  EXPECT_NE(sim.status().message.find("rejected"), std::string::npos);
  EXPECT_EQ(sim.status().applied_count, 3u);
}

TEST(LiveSimulation, LinearCriticalSpeedIsTable8sLinmodColumn) {
  EXPECT_NEAR(*thesisRig(20).status().linear_critical_speed / ft, 41.17, 0.01);  // Table 8: 41
}

TEST(LiveSimulation, HistoryIsBoundedAndRecentreClears) {
  LiveSettings s;
  s.history = 1.0;
  s.initial_speed = 40 * ft;
  const ParameterSet p = thesisParameterSet();
  LiveSimulation sim(p.name, p.values, s);
  sim.enqueue(Intent{1, Kick{KickKind::Velocity, 0.05}});
  sim.advance(3.0);
  EXPECT_LE(sim.history().size(), static_cast<std::size_t>(1.0 / s.sample_interval) + 2);
  EXPECT_GE(sim.history().front().t, sim.time() - 1.0 - 1e-9);
  const auto& h = sim.history();
  const auto tail = sim.samplesAfter(h[h.size() - 21].t);
  ASSERT_EQ(tail.size(), 20u);
  EXPECT_EQ(tail.back().t, sim.time());
  ASSERT_NE(sim.classify().cls, LiveClass::Stable);
  sim.enqueue(Intent{2, Recentre{}});
  sim.advance(0.5);
  EXPECT_EQ(sim.state().norm(), 0.0);
  // The classification starts over at the re-centre: centred, not the motion before it.
  EXPECT_EQ(sim.classify().cls, LiveClass::Stable);
  EXPECT_EQ(sim.classify().amplitude, 0.0);
}

TEST(LiveClassifier, SeesStableHuntingAndFlange) {
  std::vector<double> t, x;
  const double w = 20;  // rad/s
  for (int i = 0; i <= 800; ++i) {
    t.push_back(i * 0.005);
    x.push_back(1e-3 * std::sin(w * t.back()));
  }
  auto flags = std::make_unique<bool[]>(t.size());
  std::span<const bool> f(flags.get(), t.size());
  LiveClassification c = classifyLiveWindow(t, x, f);
  EXPECT_EQ(c.cls, LiveClass::SmallAmplitudeHunting);
  EXPECT_NEAR(c.amplitude, 1e-3, 1e-6);
  EXPECT_NEAR(c.frequency, w, 0.05);
  flags[790] = true;
  EXPECT_EQ(classifyLiveWindow(t, x, f).cls, LiveClass::FlangeContact);
  flags[790] = false;
  // zeta = 0.05 at 20 rad/s: e^-2 over the 2 s between the halves.
  for (std::size_t i = 0; i < t.size(); ++i) x[i] *= std::exp(-0.05 * w * t[i]);
  c = classifyLiveWindow(t, x, f);
  EXPECT_EQ(c.cls, LiveClass::Stable);
  EXPECT_TRUE(c.decaying);
  for (auto& v : x) v *= 1e-3;  // below the centred threshold
  c = classifyLiveWindow(t, x, f);
  EXPECT_EQ(c.cls, LiveClass::Stable);
  EXPECT_FALSE(c.decaying);
}

TEST(LivePacer, TracksTheClockTimesTheSlowMotionFactor) {
  ManualLiveClock clock;
  LiveSimulation sim = thesisRig(20);
  LivePacer pacer(1.0);
  pacer.start(clock.seconds(), sim.time());
  // Irregular ticks, as a loaded machine gives them.
  for (int i = 0; i < 200; ++i) {
    clock.advance(0.004 + 0.002 * (i % 7));
    sim.advance(pacer.target(clock.seconds(), sim.time()) - sim.time());
  }
  const double wall = clock.seconds();
  EXPECT_NEAR(sim.time(), wall, sim.settings().sample_interval);
  pacer.setSlowMotion(0.25, clock.seconds());
  const double t0 = sim.time(), w0 = clock.seconds();
  for (int i = 0; i < 400; ++i) {
    clock.advance(0.01);
    sim.advance(pacer.target(clock.seconds(), sim.time()) - sim.time());
  }
  EXPECT_NEAR(sim.time() - t0, 0.25 * (clock.seconds() - w0), sim.settings().sample_interval);
  EXPECT_EQ(pacer.droppedTime(), 0.0);
  pacer.setSlowMotion(0.001, clock.seconds());
  EXPECT_EQ(pacer.slowMotion(), kMinSlowMotion);
  pacer.setSlowMotion(7, clock.seconds());
  EXPECT_EQ(pacer.slowMotion(), kMaxSlowMotion);
}

TEST(LivePacer, GivesUpLagInsteadOfRacing) {
  ManualLiveClock clock;
  LivePacer pacer(1.0, 0.25);
  pacer.start(clock.seconds(), 0.0);
  clock.advance(3.0);  // the model was stuck for 3 s
  EXPECT_DOUBLE_EQ(pacer.target(clock.seconds(), 0.0), 0.25);
  EXPECT_DOUBLE_EQ(pacer.droppedTime(), 2.75);
  clock.advance(0.1);  // and runs at real time from there
  EXPECT_DOUBLE_EQ(pacer.target(clock.seconds(), 0.25), 0.35);
}

}  // namespace
}  // namespace rrw
