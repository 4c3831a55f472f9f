// The thesis's measured and computed tables, transcribed as printed (imperial units), so that
// tests, `rollerrig-cli validate` and the UI's overlays compare against one copy.
#pragma once

#include <span>

#include "rrw/parameters.hpp"

namespace rrw::thesis {

// Tables 2 (experiment) and 6 (LINMOD): damping ratio and natural frequency of the initial
// condition response.
struct DampingRow {
  double speed_ft_s;
  double warp_stiffness_lbft;  // K_w, lbf ft/rad
  double yaw_stiffness_lbft;  // K_theta, lbf ft/rad
  double damping_ratio;
  double natural_frequency_rad_s;
};

// Tables 4 (experiment) and 8 (LINMOD, NLINMOD): hunting speed per stiffness setup.
struct HuntingRow {
  double yaw_stiffness_lbft;
  double warp_stiffness_lbft;
  double linmod_ft_s;
  double nlinmod_ft_s;
  double experiment_ft_s;  // Table 4
};

std::span<const DampingRow> table2Experiment();  // 22 rows
std::span<const DampingRow> table6Linmod();  // 23 rows
std::span<const HuntingRow> table8Hunting();  // 7 rows

// A row's stiffness setup: `base` with the yaw and warp stiffnesses given in lbf ft/rad (as the
// tables print them) converted to SI. Every other value stays the base's.
Parameters setupParameters(const Parameters& base, double yaw_stiffness_lbft,
                           double warp_stiffness_lbft);
// The same on the thesis parameter set (vt-1989, creep factor 0.70), what the tables were
// computed and measured with.
Parameters setupParameters(double yaw_stiffness_lbft, double warp_stiffness_lbft);

// The tolerances this program is held to against the tables (`rollerrig-cli validate` and the
// tests). Table 6 (LINMOD): damping ratio within 0.002, natural frequency within 1% (issue 2).
inline constexpr double kTable6DampingRatioTolerance = 0.002;
inline constexpr double kTable6FrequencyTolerance = 0.01;  // relative
// Table 8, LINMOD column: the linear critical speed within 1 ft/s.
inline constexpr double kTable8LinmodTolerance_ft_s = 1.0;
// Table 8, NLINMOD column (issue 3): the first sustained flange-contact speed within 3 ft/s for
// the corrected model, which sits 1-3 ft/s below it, and within 2 ft/s in the thesis-listing
// mode (docs/nonlinear-model.md).
inline constexpr double kTable8NlinmodTolerance_ft_s = 3.0;
inline constexpr double kTable8NlinmodListingTolerance_ft_s = 2.0;

}  // namespace rrw::thesis
