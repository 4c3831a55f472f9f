// Release detection, cross-correlation shift and residual: against hand calculations, exact
// parabolas and shifted copies, and the synthetic recordings whose release time and model are
// known (recording_synth.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "rrw/linear_response.hpp"
#include "rrw/presets.hpp"
#include "rrw/recording_alignment.hpp"
#include "rrw/recording_readers.hpp"
#include "rrw/recording_speed.hpp"
#include "rrw/recording_synth.hpp"

using namespace rrw;

namespace {

// A synthetic raw recording read back through its profile, as the GUI imports it.
Recording synthetic(double speed, double release, std::uint64_t seed, double rate = 200) {
  const Parameters p = thesisParameterSet().values;
  SyntheticRecordingSpec spec;
  spec.speed = speed;
  spec.release_time = release;
  spec.seed = seed;
  spec.sample_rate = rate;
  const ImportProfile rig = syntheticRigProfile(p);
  std::istringstream in(synthesizeRawRecording(p, spec, rig));
  return *readRawRecording(in, "synthetic.csv", rig, {});
}

std::vector<double> column(const TimeHistory& h, StateIndex k) {
  std::vector<double> v;
  for (const Sample& s : h) v.push_back(s.q[k]);
  return v;
}
std::vector<double> times(const TimeHistory& h) {
  std::vector<double> v;
  for (const Sample& s : h) v.push_back(s.t);
  return v;
}

// A decaying oscillation on a grid, zero before t0 (a held truck let go at t0, but with a
// step in velocity so the correlation has a sharp feature).
double ringing(double t, double t0) {
  if (t < t0) return 0;
  const double tau = t - t0;
  return std::exp(-0.8 * tau) * std::sin(9.0 * tau) + 0.3 * std::exp(-2.0 * tau);
}

}  // namespace

TEST(RecordingResidual, HandCalculation) {
  // Simulation: y = t on [0, 2] (two samples, so every value in between is interpolated).
  const std::vector<double> ts{0, 2}, ys{0, 2};
  const std::vector<double> tr{0, 1, 2}, yr{1, 2, 3};
  // No shift: residuals 1 - 0, 2 - 1, 3 - 2 = 1, 1, 1 -> RMS 1.
  Residual r = recordingResidual(tr, yr, 0.0, ts, ys);
  ASSERT_EQ(r.value.size(), 3u);
  EXPECT_DOUBLE_EQ(r.value[0], 1.0);
  EXPECT_DOUBLE_EQ(r.value[2], 1.0);
  EXPECT_DOUBLE_EQ(r.rms, 1.0);
  // Shift 0.5: the recording's samples land at 0.5, 1.5, 2.5; the last is outside [0, 2].
  // Residuals 1 - 0.5 = 0.5 and 2 - 1.5 = 0.5 -> RMS 0.5.
  r = recordingResidual(tr, yr, 0.5, ts, ys);
  ASSERT_EQ(r.t.size(), 2u);
  EXPECT_DOUBLE_EQ(r.t[0], 0.5);
  EXPECT_DOUBLE_EQ(r.t[1], 1.5);
  EXPECT_DOUBLE_EQ(r.rms, 0.5);
  // Recording 0, 3, 0 against y = t with shift 0: residuals 0, 2, -2 -> RMS sqrt(8/3).
  const std::vector<double> yr2{0, 3, 0};
  EXPECT_NEAR(recordingResidual(tr, yr2, 0.0, ts, ys).rms, std::sqrt(8.0 / 3.0), 1e-15);
  // No overlap at all.
  EXPECT_TRUE(recordingResidual(tr, yr, 10.0, ts, ys).t.empty());
  EXPECT_EQ(recordingResidual(tr, yr, 10.0, ts, ys).rms, 0.0);
}

TEST(RecordingResidual, StrideKeepsAtMostMaxPoints) {
  std::vector<double> t(1001), y(1001, 1.0);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.01 * static_cast<double>(i);
  const std::vector<double> ts{0, 10}, ys{0, 0};
  const Residual r = recordingResidual(t, y, 0.0, ts, ys, 100);
  EXPECT_LE(r.t.size(), 100u);
  EXPECT_GE(r.t.size(), 90u);
  EXPECT_DOUBLE_EQ(r.rms, 1.0);
}

TEST(CrossCorrelationShift, RecoversAKnownShiftBelowTheSampleStep) {
  // Recording at 100 Hz from t = 0, released at 0.3 s; simulation at 1 kHz released at 0.
  // The recording drawn at t + s matches the simulation for s = -0.3 + 0.0037 (a shift that is
  // no whole number of recording samples: 0.0037 = 0.37 of a sample).
  const double truth = -0.3 + 0.0037;
  std::vector<double> tr, yr, ts, ys;
  for (int i = 0; i <= 400; ++i) {
    tr.push_back(0.01 * i);
    yr.push_back(ringing(0.01 * i + truth, 0.0));
  }
  for (int i = 0; i <= 3000; ++i) {
    ts.push_back(0.001 * i);
    ys.push_back(ringing(0.001 * i, 0.0));
  }
  const auto e = crossCorrelationShift(tr, yr, ts, ys, -1.0, 1.0);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->step, 0.01, 1e-12);
  EXPECT_NEAR(e->shift, truth, 0.2 * e->step);
  EXPECT_GT(e->correlation, 0.99);
  // The search range bounds the answer.
  const auto bounded = crossCorrelationShift(tr, yr, ts, ys, 0.0, 1.0);
  ASSERT_TRUE(bounded);
  EXPECT_GE(bounded->shift, 0.0);
  // A constant signal has nothing to correlate.
  const std::vector<double> flat(tr.size(), 2.0);
  EXPECT_FALSE(crossCorrelationShift(tr, flat, ts, ys, -1.0, 1.0));
}

TEST(CrossCorrelationShift, SyntheticRecordingAgainstTheLinearModel) {
  // The synthetic recording is the linear model's response, held until the release at 0.73 s;
  // the simulation starts at its release (t = 0). So the shift is -0.73 s, and the estimate
  // must land within one sample (5 ms at 200 Hz).
  const double speed = 19.85 * 0.3048;
  const Recording rec = synthetic(speed, 0.73, 7);
  LinearRunSettings s;
  s.speed = speed;
  s.duration = 4;
  s.step = 1e-3;
  s.initial = thesisInitialState();
  const TimeHistory sim = linearResponse(thesisParameterSet().values, s);
  const auto e =
      crossCorrelationShift(rec.t, rec.channel(Channel::X), times(sim), column(sim, kX), -2.0, 2.0);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->shift, -0.73, 0.005);
  EXPECT_GT(e->correlation, 0.95);
}

TEST(ReleaseDetection, ParabolaAndReleasedOscillatorOnsets) {
  // y = 5 until t = 1.2345, then 5 - 3 (t - 1.2345)^2: the fit of sqrt(dev) on t through the
  // samples between the levels is exact for a parabola, whatever the sample times.
  std::vector<double> t, pure, osc;
  for (int i = 0; i < 400; ++i) {
    const double ti = 0.01 * i;
    const double tau = std::max(0.0, ti - 1.2345);
    t.push_back(ti);
    pure.push_back(5 - 3 * tau * tau);
    // An oscillator released from rest: dev = 1 - cos(8 tau) = 2 sin^2(4 tau), so sqrt(dev) =
    // sqrt(2) sin(4 tau), which bends by 5% before the upper level (8 tau ~ 1.05): the line
    // through it starts about 5 ms early, half of one 10 ms sample.
    osc.push_back(std::cos(8 * tau));
  }
  const auto r = detectReleaseTime(t, pure);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, 1.2345, 1e-9);
  const auto o = detectReleaseTime(t, osc);
  ASSERT_TRUE(o);
  EXPECT_NEAR(*o, 1.2345 - 0.005, 0.001);
}

TEST(ReleaseDetection, SyntheticRecordingsAtTheirKnownRelease) {
  // Noise 0.002 in per transducer, 200 Hz: within two samples (10 ms) at three speeds and
  // release times.
  struct Case {
    double speedFps, release;
    std::uint64_t seed;
  };
  for (const Case& c : {Case{14.18, 0.5, 1}, Case{19.85, 0.73, 2}, Case{25.53, 1.1, 3}}) {
    const Recording rec = synthetic(c.speedFps * 0.3048, c.release, c.seed);
    const auto r = detectReleaseTime(rec.t, rec.channel(Channel::X));
    ASSERT_TRUE(r) << c.speedFps;
    EXPECT_NEAR(*r, c.release, 0.010) << c.speedFps;
  }
}

TEST(ReleaseDetection, NothingWithoutARelease) {
  std::vector<double> t, y;
  for (int i = 0; i < 200; ++i) {
    t.push_back(0.01 * i);
    y.push_back(1e-3 * std::sin(1.7 * i));  // noise-like, never leaves its band
  }
  EXPECT_FALSE(detectReleaseTime(t, y));
  EXPECT_FALSE(detectReleaseTime(std::vector<double>{0, 1}, std::vector<double>{0, 1}));
}

TEST(RecordingSpeed, FromTheExampleHeaderAndOtherForms) {
  EXPECT_NEAR(*recordingSpeedFromComments(
                  {"SYNTHETIC recording", "speed 14.18 ft/s (4.322 m/s); released at t = 0.5 s"}),
              14.18 * 0.3048, 1e-12);
  EXPECT_NEAR(*recordingSpeedFromComments({"rig Speed: 6.05 m/s"}), 6.05, 1e-12);
  EXPECT_NEAR(*recordingSpeedFromComments({"speed=36 km/h"}), 10.0, 1e-12);
  EXPECT_FALSE(recordingSpeedFromComments({"speed unknown", "12 ft/s"}));
  EXPECT_FALSE(recordingSpeedFromComments({"speed 0 ft/s"}));
  EXPECT_FALSE(recordingSpeedFromComments({}));
}

TEST(RecordingSpeed, HostileCommentsGiveAMessageNeverACrash) {
  // 1e999 made std::stod throw out_of_range through the GUI's event loop (an abort).
  const CommentSpeed huge = speedFromComments({"rig run 7", "speed 1e999 ft/s"});
  EXPECT_FALSE(huge.speed);
  EXPECT_NE(huge.problem.find("comment 2"), std::string::npos) << huge.problem;
  EXPECT_NE(huge.problem.find("1e999"), std::string::npos) << huge.problem;
  EXPECT_NE(huge.problem.find("out of range"), std::string::npos) << huge.problem;
  // 200 000 blanks after "speed": std::regex recursed once per character and overflowed the
  // stack (SIGSEGV). The scan is linear in the line's length.
  const std::string blanks = "speed" + std::string(200000, ' ');
  EXPECT_NEAR(*recordingSpeedFromComments({blanks + "19.85 ft/s"}), 19.85 * 0.3048, 1e-12);
  EXPECT_FALSE(recordingSpeedFromComments({blanks}));
  // A refused comment does not hide a good one after it, and is still reported.
  const CommentSpeed later = speedFromComments({"speed -3 ft/s", "speed 4 m/s"});
  ASSERT_TRUE(later.speed);
  EXPECT_DOUBLE_EQ(*later.speed, 4.0);
  EXPECT_NE(later.problem.find("comment 1: speed -3 is not a positive speed"), std::string::npos)
      << later.problem;
  EXPECT_FALSE(recordingSpeedFromComments({"speed inf ft/s", "speed nan m/s", "speed . mph"}));
  EXPECT_NEAR(*recordingSpeedFromComments({"SPEED = +20 FPS"}), 20 * 0.3048, 1e-12);
  EXPECT_NEAR(*recordingSpeedFromComments({"speed 3.6e1 KM/H"}), 10.0, 1e-12);
  EXPECT_FALSE(recordingSpeedFromComments({"speed 20 fpsx"}));  // a unit is a whole word
  EXPECT_FALSE(recordingSpeedFromComments({"speedo 20"}));
}
