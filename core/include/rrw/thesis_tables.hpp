// The thesis's measured and computed tables, transcribed as printed (imperial units), so that
// tests, `rollerrig-cli validate` and the UI's overlays compare against one copy.
#pragma once

#include <span>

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

}  // namespace rrw::thesis
