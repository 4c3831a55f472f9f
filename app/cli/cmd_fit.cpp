// rollerrig-cli fit: damping ratio and natural frequency of a recording or a simulated run, by
// the decaying-sinusoid fit the thesis used (4.5).
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "cli_common.hpp"
#include "recording_input.hpp"
#include "rrw/decay_fit.hpp"
#include "rrw/recording_alignment.hpp"

namespace rrw::cli {
namespace {

struct FitOptions {
  RecordingInput input;
  std::string column;
  double from = -HUGE_VAL, to = HUGE_VAL;
  bool fromGiven = false;
  std::string units = "imperial";
  bool json = false;
  std::string csv;
};

void run(FitOptions& o) {
  Channel channel = Channel::X;
  if (!o.column.empty()) {
    parseChannel(o.column, channel);
    o.input.thesis_channel = channel;
  }
  const Recording r = readRecordingInput(o.input);
  if (o.column.empty()) {
    // A LAT/YAW/WARP file holds one quantity: fit that one.
    for (Channel c : kChannels)
      if (r.has(c) && !r.has(Channel::X)) {
        channel = c;
        break;
      }
  }
  if (!r.has(channel))
    throw InputError(inputName(o.input.file) + ": has no " + std::string(channelName(channel)) +
                     " column");
  // Without --from the window starts where the GUI's does: at the release the recording's
  // largest motion shows (x when present; detectReleaseTime, recording_alignment.hpp), so a
  // recording that sits still before its release is not fitted from its flat start.
  std::optional<double> release;
  if (!o.fromGiven) {
    const Channel rc = r.has(Channel::X) ? Channel::X : channel;
    release = detectReleaseTime(r.t, r.channel(rc));
    if (release) o.from = *release;
  }
  DecayFitOptions fo;
  fo.from = o.from;
  fo.to = o.to;
  DecayFit f;
  try {
    f = fitDecayingSinusoid(r.t, r.channel(channel), fo);
  } catch (const InputError& e) {
    throw InputError(inputName(o.input.file) + ": " + std::string(channelName(channel)) + ": " +
                     e.what());
  }

  if (!f.warning.empty())
    std::fprintf(stderr, "rollerrig-cli: warning: %s: %s\n", inputName(o.input.file).c_str(),
                 f.warning.c_str());
  const UnitSystem units = o.units == "si" ? UnitSystem::SI : UnitSystem::Imperial;
  const bool isLength = channel == Channel::X;
  const double k = isLength ? fromSi(1.0, Dimension::Length, units) : 1.0;
  const std::string unit = isLength ? std::string(unitLabel(Dimension::Length, units)) : "rad";

  if (!o.csv.empty()) {
    std::ostringstream csv;
    csv << "t [s]," << channelName(channel) << " [" << unit << "],fit [" << unit << "],residual ["
        << unit << "]\n";
    csv.precision(10);
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r.t[i] < o.from || r.t[i] > o.to) continue;
      const double y = r.channel(channel)[i], m = f(r.t[i]);
      csv << r.t[i] << ',' << y * k << ',' << m * k << ',' << (y - m) * k << '\n';
    }
    writeCsvTarget(o.csv, csv.str());
    if (o.csv == "-") return;
  }
  const double t1 = f.time_origin;
  if (o.json) {
    printJson({{"file", o.input.file},
               {"kind", recordingKindName(r.kind)},
               {"synthetic", r.synthetic()},
               {"column", channelName(channel)},
               {"units", unitSystemName(units)},
               {"value_unit", unit},
               {"samples", f.samples},
               {"skipped_lines", r.skipped.count},
               {"time_origin_s", t1},
               {"window_from", o.fromGiven ? "given"
                               : release   ? "detected release"
                                           : "first sample"},
               {"zeta", f.value.zeta},
               {"wn_rad_s", f.value.wn},
               {"damped_frequency_rad_s", f.damped_frequency},
               {"decay_rate_1_s", f.decay_rate},
               {"amplitude", f.value.amplitude * k},
               {"phase_rad", f.value.phase},
               {"offset", f.value.offset * k},
               {"stderr",
                {{"zeta", f.standard_error.zeta},
                 {"wn_rad_s", f.standard_error.wn},
                 {"amplitude", f.standard_error.amplitude * k},
                 {"phase_rad", f.standard_error.phase},
                 {"offset", f.standard_error.offset * k}}},
               {"rms_residual", f.rms_residual * k},
               {"status", fitStatusName(f.status)},
               {"warning", f.warning.empty() ? nlohmann::ordered_json(nullptr)
                                             : nlohmann::ordered_json(f.warning)},
               {"iterations", f.iterations}});
    return;
  }
  std::printf("Decaying-sinusoid fit of %s in %s%s: %zu samples from t = %.6g s%s\n",
              std::string(channelName(channel)).c_str(), inputName(o.input.file).c_str(),
              r.synthetic() ? " (SYNTHETIC)" : "", f.samples, t1,
              release ? " (the detected release; --from overrides)" : "");
  std::printf("  zeta      = %.5f +- %.5f\n", f.value.zeta, f.standard_error.zeta);
  std::printf("  wn        = %.5f +- %.5f rad/s (damped %.5f rad/s)\n", f.value.wn,
              f.standard_error.wn, f.damped_frequency);
  std::printf("  amplitude = %.6g +- %.2g %s, phase %.5f +- %.5f rad, offset %.6g +- %.2g %s\n",
              f.value.amplitude * k, f.standard_error.amplitude * k, unit.c_str(), f.value.phase,
              f.standard_error.phase, f.value.offset * k, f.standard_error.offset * k,
              unit.c_str());
  std::printf("  rms residual %.4g %s; %s after %d iterations (+- one standard error)\n",
              f.rms_residual * k, unit.c_str(), std::string(fitStatusName(f.status)).c_str(),
              f.iterations);
}

}  // namespace

void registerFitCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<FitOptions>();
  auto* cmd = app.add_subcommand(
      "fit", "Fit A exp(-zeta wn t) sin(wn sqrt(1-zeta^2) t + phi) + c to a recording's column");
  addRecordingInputOptions(*cmd, o->input);
  cmd->footer(
      "The least-squares fit of the thesis (4.5) to a column of a recording: raw four-\n"
      "channel (with its import profile), processed (t, x, yaw, warp; also simulate's\n"
      "CSV) or the thesis programs' LAT, YAW, WARP. Prints zeta, wn, amplitude, phase and\n"
      "offset with their standard errors, and the RMS residual. Without --from the window\n"
      "starts at the release detected in the recording (as in the GUI), or at the first\n"
      "sample when none is found.");
  cmd->add_option("--column", o->column,
                  "Which coordinate to fit (default x, or the LAT/YAW/WARP "
                  "file's own)")
      ->check(CLI::IsMember({"x", "yaw", "warp"}));
  cmd->add_option(
         "--from", o->from,
         "Window start, s (default: the release, if one is detected, else the first sample)")
      ->each([o](const std::string&) { o->fromGiven = true; });
  cmd->add_option("--to", o->to, "Window end, s (default: the last sample)");
  cmd->add_option("--units", o->units, "Units of printed lengths")
      ->check(CLI::IsMember({"imperial", "si"}))
      ->capture_default_str();
  cmd->add_flag(
      "--json", o->json,
      std::string("Machine-readable JSON on stdout (\"schema\": \"") + kJsonSchema + "\")");
  addCsvOption(*cmd, o->csv, "Write t, the data, the fit and the residual over the window");
  cmd->callback([o, &exitCode] { guarded(exitCode, [&] { run(*o); }); });
}

}  // namespace rrw::cli
