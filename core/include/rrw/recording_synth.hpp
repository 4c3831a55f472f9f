// Synthetic raw recordings: what the rig's four transducers would have logged for a released
// truck, made from the linear model (the thesis's own recordings are not available). The truck
// is held at the initial state until the release, then moves as linearResponse() says; the
// sensor displacements come from sensorsFromTruck(), get Gaussian noise, and are turned into
// converter readings through the inverse of the import profile's calibration, quantised by an
// ADC. The file's header comments say SYNTHETIC and how it was made.
#pragma once

#include <cstdint>
#include <string>

#include "rrw/parameters.hpp"
#include "rrw/recording_profile.hpp"
#include "rrw/state.hpp"

namespace rrw {

struct SyntheticRecordingSpec {
  double speed = 0;  // m/s
  double sample_rate = 200;  // Hz
  double duration = 5;  // s, the whole record
  double release_time = 0.5;  // s, when the held truck is let go
  State initial = thesisInitialState();
  double sensor_noise = 0.002 * 0.0254;  // m, standard deviation per transducer
  std::uint64_t seed = 1;
  int adc_bits = 12;  // converter resolution over [adc_min, adc_max]
  double adc_min = 0;  // V
  double adc_max = 10;  // V
  std::string parameter_set_name;  // for the header comment
};

// The made-up rig calibration used for the bundled examples: 0.05 in/V transducers, offsets
// near mid-range, one longitudinal sensor facing backwards (sign -1), lateral sensors 10 in
// apart (the thesis gives no spacing; 10 in fits inside the 14 in wheelbase), sideframes 2 d
// apart as in `p`, a time column "time_s".
ImportProfile syntheticRigProfile(const Parameters& p);

// Checks the spec (throws InputError naming the bad field) and returns the raw file's text.
std::string synthesizeRawRecording(const Parameters& p, const SyntheticRecordingSpec& spec,
                                   const ImportProfile& rig);

}  // namespace rrw
