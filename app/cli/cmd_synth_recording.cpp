// rollerrig-cli synth-recording: a SYNTHETIC raw four-channel recording and its import profile,
// made from the linear model (how resources/recordings/ was generated).
#include <cmath>
#include <memory>

#include "cli_common.hpp"
#include "rrw/atomic_file.hpp"
#include "rrw/parameter_file.hpp"
#include "rrw/recording_synth.hpp"

namespace rrw::cli {
namespace {

struct SynthOptions {
  CommonOptions common;
  std::string profile_out;
  double speed = 0, sample_rate = 200, duration = 5, release = 0.5;
  double noise_in = 0.002;
  double x0 = -0.011;
  bool x0_given = false;
  unsigned long long seed = 1;
  int adc_bits = 12;
};

void run(const SynthOptions& o) {
  if (o.common.csv.empty() || o.common.csv == "-")
    throw InputError("--csv: give the raw recording's file name (the profile goes beside it)");
  const ParameterSet set = o.common.resolveParameters();
  SyntheticRecordingSpec spec;
  spec.speed = o.common.speedToSi(o.speed, "--speed");
  spec.sample_rate = o.sample_rate;
  spec.duration = o.duration;
  spec.release_time = o.release;
  spec.initial = State::Zero();
  spec.initial[kX] = o.x0_given ? o.common.lengthToSi(o.x0) : -0.011 * kMetresPerFoot;
  if (!std::isfinite(o.noise_in) || o.noise_in < 0)
    throw InputError("--noise: must be a finite number >= 0");
  spec.sensor_noise = o.noise_in * 0.0254;
  spec.seed = o.seed;
  spec.adc_bits = o.adc_bits;
  spec.parameter_set_name = set.name;
  ImportProfile rig = syntheticRigProfile(set.values);
  std::string profilePath = o.profile_out;
  if (profilePath.empty()) {
    std::filesystem::path p(o.common.csv);
    p.replace_extension(".profile.json");
    profilePath = p.string();
  }
  rig.name = std::filesystem::path(o.common.csv).filename().string();
  writeFileAtomically(o.common.csv, synthesizeRawRecording(set.values, spec, rig));
  saveImportProfile(profilePath, rig);
  if (o.common.json) {
    printJson({{"csv", o.common.csv}, {"profile", profilePath}, {"synthetic", true}});
    return;
  }
  std::printf("wrote %s (SYNTHETIC raw recording) and %s (its import profile)\n",
              o.common.csv.c_str(), profilePath.c_str());
}

}  // namespace

void registerSynthRecordingCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<SynthOptions>();
  auto* cmd = app.add_subcommand(
      "synth-recording",
      "Write a SYNTHETIC raw four-channel recording of a released truck, from the linear model, "
      "with its import profile");
  addCommonOptions(*cmd, o->common);
  cmd->footer(
      "The transducers' noise and a 12-bit converter over 0..10 V are simulated; the\n"
      "recording says SYNTHETIC in its header, and so does every fit of it.");
  cmd->add_option("--speed", o->speed, "Forward speed, in --units")->required();
  cmd->add_option("--csv", o->common.csv,
                  "The raw recording to write (its import profile goes beside it, see "
                  "--profile-out)")
      ->type_name("FILE")
      ->required();
  cmd->add_option("--profile-out", o->profile_out,
                  "Import profile to write (default: the --csv name with .profile.json)")
      ->type_name("FILE");
  cmd->add_option("--sample-rate", o->sample_rate, "Hz")->capture_default_str();
  cmd->add_option("--duration", o->duration, "Record length, s")->capture_default_str();
  cmd->add_option("--release", o->release, "Time the held truck is let go, s")
      ->capture_default_str();
  cmd->add_option("--noise", o->noise_in, "Transducer noise, in rms")->capture_default_str();
  cmd->add_option("--x0", o->x0, "Initial lateral displacement, in --units (default -0.011 ft)")
      ->each([o](const std::string&) { o->x0_given = true; });
  cmd->add_option("--seed", o->seed, "Noise seed")->capture_default_str();
  cmd->add_option("--adc-bits", o->adc_bits, "Converter resolution over 0..10 V")
      ->capture_default_str();
  cmd->callback([o, &exitCode] { guarded(exitCode, [&] { run(*o); }); });
}

}  // namespace rrw::cli
