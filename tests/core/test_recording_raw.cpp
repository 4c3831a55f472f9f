// Raw four-channel recordings: the sensor kinematics against motions whose sensor readings are
// known by geometry, import profiles, and the raw reader end to end on synthetic recordings.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "rrw/decay_fit.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/presets.hpp"
#include "rrw/recording_readers.hpp"
#include "rrw/recording_synth.hpp"
#include "rrw/truck_kinematics.hpp"

using namespace rrw;

namespace {

const SensorLayout kLayout{0.254, 0.2222};  // b = 10 in, 2 d = 8.75 in, in m

ImportProfile indexProfile() {
  ImportProfile p;
  p.length_unit = "mm";
  p.lateral_sensor_spacing = 254;
  p.sideframe_separation = 222.2;
  p.time_column = {"", 1};
  p.sensor(Sensor::LateralFront) = {{"", 2}, 1.0, 0.0, 1.0};
  p.sensor(Sensor::LateralRear) = {{"", 3}, 1.0, 0.0, 1.0};
  p.sensor(Sensor::LongitudinalLeft) = {{"", 4}, 1.0, 0.0, 1.0};
  p.sensor(Sensor::LongitudinalRight) = {{"", 5}, 1.0, 0.0, 1.0};
  return p;
}

std::string rawError(const std::string& text, const ImportProfile& p) {
  std::istringstream in(text);
  try {
    readRawRecording(in, "raw.csv", p, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string profileError(const std::string& json) {
  try {
    parseImportProfileJson(json, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Motions whose sensor readings follow from the geometry alone, without the formulas under test.
TEST(SensorKinematics, RigidYawOfTheWholeTruckIsYawWithoutWarp) {
  // The truck turns by psi about its centre as one body: the lateral points at s = +-b/2 move by
  // +-psi b/2, the sideframe at x = +d moves back by psi d, the one at x = -d forward by psi d.
  const double psi = 2e-3;
  const SensorDisplacements s{psi * kLayout.lateral_spacing / 2, -psi * kLayout.lateral_spacing / 2,
                              -psi * kLayout.sideframe_separation / 2,
                              psi * kLayout.sideframe_separation / 2};
  const TruckDisplacement t = truckFromSensors(s, kLayout);
  EXPECT_NEAR(t.x, 0, 1e-18);
  EXPECT_NEAR(t.yaw, psi, 1e-15);
  EXPECT_NEAR(t.warp, 0, 1e-15);
}

TEST(SensorKinematics, PureWarpSlidesTheSideframesWithoutTurningThem) {
  // Lozenging: the sideframes stay parallel to the track (the lateral sensors read nothing) and
  // slide by -+ d theta_w, turning the wheelsets and the bolster by theta_w.
  const double w = -1.5e-3, d = kLayout.sideframe_separation / 2;
  const TruckDisplacement t = truckFromSensors({0, 0, -d * w, d * w}, kLayout);
  EXPECT_NEAR(t.yaw, 0, 1e-18);
  EXPECT_NEAR(t.warp, w, 1e-15);
}

TEST(SensorKinematics, LateralShiftMovesBothLateralPointsAlike) {
  const TruckDisplacement t = truckFromSensors({3e-3, 3e-3, 0, 0}, kLayout);
  EXPECT_DOUBLE_EQ(t.x, 3e-3);
  EXPECT_EQ(t.yaw, 0.0);
  EXPECT_EQ(t.warp, 0.0);
}

TEST(SensorKinematics, ForwardAndInverseAgree) {
  const TruckDisplacement in{1.2e-3, -4e-4, 7e-4};
  const TruckDisplacement out = truckFromSensors(sensorsFromTruck(in, kLayout), kLayout);
  EXPECT_NEAR(out.x, in.x, 1e-18);
  EXPECT_NEAR(out.yaw, in.yaw, 1e-16);
  EXPECT_NEAR(out.warp, in.warp, 1e-16);
}

TEST(SensorKinematics, AgreesWithThe3DViewsBodyPoses) {
  // truck_kinematics.hpp places the bodies for the 3D view from the same inertia terms; the
  // measured points, taken on its sideframe poses, must read what sensorsFromTruck says.
  // Sideframe 0 is its +y side, the "left" (+x_T) side here.
  const Parameters p = thesisParameterSet().values;
  const SensorLayout g{0.254, 2 * p.half_sideframe_separation};
  for (const TruckDisplacement& t :
       {TruckDisplacement{1e-6, 0, 0}, TruckDisplacement{0, 2e-6, 0},
        TruckDisplacement{0, 0, -3e-6}, TruckDisplacement{1e-6, -2e-6, 3e-6}}) {
    State q = State::Zero();
    q[kX] = t.x;
    q[kYaw] = t.yaw;
    q[kWarp] = t.warp;
    const TruckPoses rest = truckPoses(p, State::Zero()), moved = truckPoses(p, q);
    auto lateralAt = [&](const TruckPoses& poses, double s) {
      const BodyPose& f = poses.sideframes[0];
      return f.y + s * std::sin(f.yaw);
    };
    const SensorDisplacements s = sensorsFromTruck(t, g);
    const double b = g.lateral_spacing;
    // The poses use finite rotations: their second-order terms, d theta^2 / 2 ~ 5e-13 m here,
    // are the only difference allowed (the first-order terms are ~1e-7 m).
    EXPECT_NEAR(s.lateral_front, lateralAt(moved, b / 2) - lateralAt(rest, b / 2), 2e-12);
    EXPECT_NEAR(s.lateral_rear, lateralAt(moved, -b / 2) - lateralAt(rest, -b / 2), 2e-12);
    EXPECT_NEAR(s.longitudinal_left, moved.sideframes[0].x - rest.sideframes[0].x, 2e-12);
    EXPECT_NEAR(s.longitudinal_right, moved.sideframes[1].x - rest.sideframes[1].x, 2e-12);
  }
}

TEST(ImportProfile, RoundTripsThroughJson) {
  const ImportProfile p = syntheticRigProfile(thesisParameterSet().values);
  const ImportProfile q = parseImportProfileJson(toImportProfileJson(p), "p.json");
  EXPECT_EQ(p, q);
  ImportProfile r = indexProfile();
  r.has_time_column = false;
  r.sample_rate = 500;
  r.time_column = {};  // not written without a time column
  EXPECT_EQ(parseImportProfileJson(toImportProfileJson(r), "p.json"), r);
  EXPECT_NEAR(p.layoutSi().sideframe_separation,
              2 * thesisParameterSet().values.half_sideframe_separation, 1e-6);
}

TEST(ImportProfile, BadProfilesSayWhatIsWrong) {
  const std::string good = toImportProfileJson(syntheticRigProfile(thesisParameterSet().values));
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_EQ(profileError(good), "");
  EXPECT_EQ(profileError(edit("\"gain\": 0.05", "\"gain\": 0")),
            "p.json: sensors.lateral_front: gain: must not be 0");
  EXPECT_EQ(profileError(edit("\"sign\": 1.0", "\"sign\": 2")),
            "p.json: sensors.lateral_front: sign: must be 1 or -1");
  EXPECT_EQ(
      profileError(edit("\"lateral_sensor_spacing\": 10.0", "\"lateral_sensor_spacing\": -1")),
      "p.json: lateral_sensor_spacing: must be > 0");
  EXPECT_EQ(profileError(edit("\"length_unit\": \"in\"", "\"length_unit\": \"yd\"")),
            "p.json: length_unit: unknown length unit 'yd' (known: m, mm, cm, ft, in)");
  EXPECT_EQ(profileError(edit("\"unit\": \"s\"", "\"unit\": \"s\", \"sample_rate_hz\": 100")),
            "p.json: time: give either \"column\" (a time column) or \"sample_rate_hz\"");
  EXPECT_EQ(profileError(edit("\"lateral_rear\"", "\"lateral_back\"")),
            "p.json: sensors: unknown key 'lateral_back'");
  EXPECT_EQ(profileError(edit("\"column\": \"time_s\"", "\"column\": 0")),
            "p.json: time: column: a position counts from 1 (got 0)");
  EXPECT_EQ(profileError(edit("\"format_version\": 1", "\"format_version\": 2")),
            "p.json: unsupported format_version 2 (this program reads 1)");
  const std::string broken = profileError("{\n  \"format\": \n}");
  EXPECT_NE(broken.find("p.json: malformed JSON"), std::string::npos) << broken;
  EXPECT_NE(broken.find("line 3, column 1"), std::string::npos) << broken;
}

TEST(RawRecording, CalibrationAndKinematicsEndToEnd) {
  // Readings built by hand: reading = offset + displacement / (sign * gain), in volts.
  ImportProfile p = syntheticRigProfile(thesisParameterSet().values);
  const SensorLayout g = p.layoutSi();
  const TruckDisplacement truth{2e-3, -3e-4, 5e-4};
  const SensorDisplacements s = sensorsFromTruck(truth, g);
  const double in = 0.0254;
  auto volts = [&](Sensor k, double m) {
    const SensorCalibration& c = p.sensor(k);
    return c.offset + m / in / (c.sign * c.gain);
  };
  std::ostringstream text;
  text.precision(17);
  text << "# bench check\ntime_s,lat_front_V,lat_rear_V,long_left_V,long_right_V\n";
  text << "0," << volts(Sensor::LateralFront, 0) << ',' << volts(Sensor::LateralRear, 0) << ','
       << volts(Sensor::LongitudinalLeft, 0) << ',' << volts(Sensor::LongitudinalRight, 0) << '\n';
  text << "0.005," << volts(Sensor::LateralFront, s.lateral_front) << ','
       << volts(Sensor::LateralRear, s.lateral_rear) << ','
       << volts(Sensor::LongitudinalLeft, s.longitudinal_left) << ','
       << volts(Sensor::LongitudinalRight, s.longitudinal_right) << '\n';
  std::istringstream stream(text.str());
  const auto r = readRawRecording(stream, "raw.csv", p, {});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, RecordingKind::Raw);
  ASSERT_EQ(r->size(), 2u);
  EXPECT_NEAR(r->channel(Channel::X)[0], 0, 1e-15);
  EXPECT_NEAR(r->channel(Channel::X)[1], truth.x, 1e-15);
  EXPECT_NEAR(r->channel(Channel::Yaw)[1], truth.yaw, 1e-13);
  EXPECT_NEAR(r->channel(Channel::Warp)[1], truth.warp, 1e-13);
}

TEST(RawRecording, ColumnsByPositionAndCaseInsensitiveNames) {
  const auto a = [&] {
    std::istringstream in("0 1 1 0 0\n1 2 0 -1 1\n");
    return readRawRecording(in, "raw.txt", indexProfile(), {});
  }();
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->channel(Channel::X)[1], 1e-3);
  EXPECT_DOUBLE_EQ(a->channel(Channel::Yaw)[1], 2e-3 / 0.254);
  ImportProfile p = syntheticRigProfile(thesisParameterSet().values);
  std::istringstream in(
      "TIME_S,LAT_FRONT_V,Lat_Rear_V,long_left_v,long_right_v\n0,5,4.87,5.12,4.95\n");
  const auto b = readRawRecording(in, "raw.csv", p, {});
  ASSERT_TRUE(b);  // readings at the offsets: the centred truck
  EXPECT_NEAR(b->channel(Channel::X)[0], 0, 1e-15);
  EXPECT_NEAR(b->channel(Channel::Warp)[0], 0, 1e-15);
}

TEST(RawRecording, ProfileAndFileThatDoNotMatch) {
  ImportProfile p = syntheticRigProfile(thesisParameterSet().values);
  p.delimiter = Delimiter::Auto;
  EXPECT_EQ(rawError("time_s,lat_front_V,lat_rear_V,long_left_V\n0,1,2,3\n", p),
            "raw.csv:1: no column 'long_right_V' for sensor longitudinal_right (the header has "
            "'time_s', 'lat_front_V', 'lat_rear_V', 'long_left_V')");
  EXPECT_EQ(rawError("0,1,2,3,4\n", p),
            "raw.csv: the profile names the time 'time_s' but the file has no header row; give "
            "its position instead");
  EXPECT_EQ(rawError("0 1 2 3\n", indexProfile()),
            "raw.csv: the profile puts sensor longitudinal_right in column 5 but rows have 4 "
            "columns");
  EXPECT_EQ(rawError("0 1 2 3 4\n0 1 2 3 4\n", indexProfile()),
            "raw.csv:2: column 1: time 0 repeats the previous row's time: time must increase");
  EXPECT_EQ(
      rawError("time_s;lat_front_V;lat_rear_V;long_left_V;long_right_V\n0;5;4.87;5.12;4.95\n", p),
      "");  // auto-detected semicolons with the names matched exactly
}

TEST(RawRecording, SyntheticRecordingFitsToTheModelsHuntingMode) {
  const ParameterSet set = thesisParameterSet();
  SyntheticRecordingSpec spec;
  spec.speed = 19.85 * 0.3048;
  spec.duration = 6;
  spec.parameter_set_name = set.name;
  const ImportProfile rig = syntheticRigProfile(set.values);
  const std::string text = synthesizeRawRecording(set.values, spec, rig);
  EXPECT_EQ(text.rfind("# SYNTHETIC", 0), 0u);
  std::istringstream in(text);
  const auto r = readRawRecording(in, "synthetic.csv", rig, {});
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->synthetic());
  EXPECT_EQ(r->size(), 1201u);
  // Held at x0 until the release.
  EXPECT_NEAR(r->channel(Channel::X)[50], -0.011 * 0.3048, 4 * 0.002 * 0.0254);
  DecayFitOptions o;
  o.from = spec.release_time;
  const DecayFit f = fitDecayingSinusoid(r->t, r->channel(Channel::X), o);
  const ModalAnalysis m = analyseModes(set.values, spec.speed);
  const Mode& h = m.modes[static_cast<std::size_t>(m.hunting_mode)];
  // Noise-limited: within 4 standard errors plus the slow real mode's 1e-3 bias (decay tests).
  EXPECT_NEAR(f.value.zeta, h.damping_ratio, 4 * f.standard_error.zeta + 1e-3);
  EXPECT_NEAR(f.value.wn, h.natural_frequency, 4 * f.standard_error.wn + 2e-3);
  // The noise of x is that of the mean of two lateral sensors: 0.002 in / sqrt(2).
  EXPECT_NEAR(f.rms_residual, 0.002 * 0.0254 / std::sqrt(2.0), 0.15 * 0.002 * 0.0254);
}

TEST(RawRecording, SynthesisRejectsImpossibleSpecs) {
  const Parameters p = thesisParameterSet().values;
  const ImportProfile rig = syntheticRigProfile(p);
  SyntheticRecordingSpec s;
  s.speed = 6;
  s.release_time = 10;
  EXPECT_THROW(synthesizeRawRecording(p, s, rig), InputError);
  s.release_time = 0.5;
  s.sample_rate = -1;
  EXPECT_THROW(synthesizeRawRecording(p, s, rig), InputError);
  s.sample_rate = 200;
  s.speed = 0;
  EXPECT_THROW(synthesizeRawRecording(p, s, rig), InputError);
}
