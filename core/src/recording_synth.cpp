#include "rrw/recording_synth.hpp"

#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "rrw/gaussian_noise.hpp"
#include "rrw/linear_response.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/recording_data.hpp"

namespace rrw {

ImportProfile syntheticRigProfile(const Parameters& p) {
  // Strings are moved in, not assigned from literals: GCC 12 at -O3 warns (-Wrestrict, a false
  // positive, GCC bug 105329) on assigning a literal over a default member string here.
  ImportProfile r;
  r.name = std::string("synthetic rig");
  r.notes =
      std::string("Calibration of the synthetic example recordings (made-up, not the 1989 rig's).");
  r.delimiter = Delimiter::Comma;
  r.length_unit = std::string("in");
  r.lateral_sensor_spacing = 10.0;
  // 2 d in inches, rounded as a rig drawing would give it.
  r.sideframe_separation = std::round(2.0 * p.half_sideframe_separation / 0.0254 * 1e4) / 1e4;
  r.has_time_column = true;
  r.time_column = {"time_s", 0};
  r.time_unit = std::string("s");
  r.sensor(Sensor::LateralFront) = {{"lat_front_V", 0}, 0.05, 5.0, 1.0};
  r.sensor(Sensor::LateralRear) = {{"lat_rear_V", 0}, 0.05, 4.87, 1.0};
  r.sensor(Sensor::LongitudinalLeft) = {{"long_left_V", 0}, 0.05, 5.12, -1.0};
  r.sensor(Sensor::LongitudinalRight) = {{"long_right_V", 0}, 0.05, 4.95, 1.0};
  return r;
}

namespace {

[[gnu::format(printf, 1, 2)]] std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

void check(const SyntheticRecordingSpec& s) {
  auto positive = [](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0)
      throw InputError(std::string(what) + " must be a finite number greater than zero");
  };
  positive(s.speed, "speed");
  positive(s.sample_rate, "sample rate");
  positive(s.duration, "duration");
  if (s.duration * s.sample_rate > 1e8) throw InputError("more than 1e8 samples requested");
  if (!std::isfinite(s.release_time) || s.release_time < 0 || s.release_time >= s.duration)
    throw InputError("release time must lie in [0, duration)");
  if (!std::isfinite(s.sensor_noise) || s.sensor_noise < 0)
    throw InputError("sensor noise must be a finite number >= 0");
  if (s.adc_bits < 1 || s.adc_bits > 24) throw InputError("ADC bits must be 1 to 24");
  if (!(s.adc_max > s.adc_min)) throw InputError("the ADC range needs min < max");
  if (!s.initial.allFinite()) throw InputError("initial state must be finite");
}

}  // namespace

std::string synthesizeRawRecording(const Parameters& p, const SyntheticRecordingSpec& spec,
                                   const ImportProfile& rig) {
  check(spec);
  for (Sensor s : kSensors)
    if (rig.sensor(s).column.name.empty() || rig.sensor(s).column.index > 0)
      throw InputError("a synthetic recording names its columns: give the rig profile names");
  if (!rig.has_time_column || rig.time_column.name.empty())
    throw InputError("a synthetic recording has a named time column");
  const SensorLayout layout = rig.layoutSi();
  const double metresPerUnit = lengthUnitToMetres(rig.length_unit, "rig length_unit");

  // Truck motion at the sample times: held, then released (t - release on the model's clock).
  const double dt = 1.0 / spec.sample_rate;
  const auto n = static_cast<std::size_t>(std::floor(spec.duration * spec.sample_rate + 1e-9)) + 1;
  const auto held =
      static_cast<std::size_t>(std::ceil(spec.release_time * spec.sample_rate - 1e-9));
  LinearRunSettings run;
  run.speed = spec.speed;
  run.step = dt;
  run.duration = static_cast<double>(n - held) * dt;
  run.initial = spec.initial;
  std::vector<State> motion;
  motion.reserve(n);
  for (std::size_t i = 0; i < held; ++i) motion.push_back(spec.initial);
  runLinear(p, run, [&](const Sample& s) {
    // Release between samples: sample i sees the model at i dt - release.
    if (motion.size() < n) motion.push_back(s.q);
    return motion.size() < n;
  });

  GaussianNoise noise(spec.seed);
  const double lsb = (spec.adc_max - spec.adc_min) / std::ldexp(1.0, spec.adc_bits);
  std::size_t clipped = 0;
  std::string body;
  body.reserve(n * 48);
  char line[160];
  for (std::size_t i = 0; i < n; ++i) {
    const State& q = motion[i];
    const SensorDisplacements d = sensorsFromTruck({q[kX], q[kYaw], q[kWarp]}, layout);
    const std::array<double, 4> metres{d.lateral_front, d.lateral_rear, d.longitudinal_left,
                                       d.longitudinal_right};
    std::array<double, 4> volts{};
    for (Sensor s : kSensors) {
      const auto k = static_cast<std::size_t>(s);
      const SensorCalibration& c = rig.sensor(s);
      const double measured = (metres[k] + spec.sensor_noise * noise()) / metresPerUnit;
      // Inverse of the profile's  displacement = sign * gain * (reading - offset).
      double v = c.offset + measured / (c.sign * c.gain);
      v = spec.adc_min + std::round((v - spec.adc_min) / lsb) * lsb;
      if (v < spec.adc_min || v > spec.adc_max) {
        v = std::clamp(v, spec.adc_min, spec.adc_max);
        ++clipped;
      }
      volts[k] = v;
    }
    std::snprintf(line, sizeof line, "%.5f,%.4f,%.4f,%.4f,%.4f\n", static_cast<double>(i) * dt,
                  volts[0], volts[1], volts[2], volts[3]);
    body += line;
  }

  const ModalAnalysis modes = analyseModes(p, spec.speed);
  std::string head;
  // Appended piece by piece (GCC 12 -O3 -Wrestrict false positive on "# " + text).
  auto comment = [&](const std::string& text) { head.append("# ").append(text).append("\n"); };
  comment("SYNTHETIC recording: made by rollerrig-cli synth-recording from the linear model,");
  comment("not measured on the rig. Four transducers (thesis 2.3), converter readings in volts.");
  comment(format("parameter set: %s (K_theta %.1f, K_w %.1f lbf ft/rad)",
                 spec.parameter_set_name.empty() ? "(unnamed)" : spec.parameter_set_name.c_str(),
                 p.yaw_stiffness / (kNewtonsPerPound * kMetresPerFoot),
                 p.warp_stiffness / (kNewtonsPerPound * kMetresPerFoot)));
  comment(
      format("speed %.2f ft/s (%.3f m/s); released at t = %.3f s from x = %.4f ft, yaw %.4g rad, "
             "warp %.4g rad",
             spec.speed / kMetresPerFoot, spec.speed, static_cast<double>(held) * dt,
             spec.initial[kX] / kMetresPerFoot, spec.initial[kYaw], spec.initial[kWarp]));
  comment(format(
      "%.6g Hz, %zu samples; sensor noise %.4g %s rms per transducer, seed %llu; %d-bit "
      "converter over %.4g..%.4g V",
      spec.sample_rate, n, spec.sensor_noise / metresPerUnit, rig.length_unit.c_str(),
      static_cast<unsigned long long>(spec.seed), spec.adc_bits, spec.adc_min, spec.adc_max));
  if (modes.hunting_mode >= 0) {
    const Mode& h = modes.modes[static_cast<std::size_t>(modes.hunting_mode)];
    comment(format("linear model's hunting mode at this speed: zeta %.4f, wn %.4f rad/s",
                   h.damping_ratio, h.natural_frequency));
  }
  if (clipped > 0) comment(format("%zu readings clipped at the converter's range", clipped));
  std::string header = rig.time_column.name;
  for (Sensor s : kSensors) header.append(",").append(rig.sensor(s).column.name);
  return head.append(header).append("\n").append(body);
}

}  // namespace rrw
