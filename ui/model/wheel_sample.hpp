// The per-wheel quantities a nonlinear run streams to the window beside its samples: only what
// the wheel panels plot and the run export writes, SI, one value type of fixed size (no heap), so
// it crosses the staging buffer like a Sample. Wheels are indexed as core's (0..3: front left,
// front right, rear left, rear right; nonlinear_forces.hpp).
#pragma once

#include <array>
#include <ostream>
#include <vector>

#include "rrw/nonlinear_simulation.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

struct WheelValues {
  double lateral_force = 0;  // F_la after saturation, N (3.3.19 and the saturation)
  double creep_longitudinal = 0;  // gamma_lo, - (3.3.1-3.3.4)
  double creep_lateral = 0;  // gamma_la, - (3.3.5-3.3.6)
  double creep_spin = 0;  // gamma_sp, 1/m (3.3.7-3.3.10)
  double saturation_ratio = 0;  // r = |F_linear| / (mu N), -; 0 with saturation off
  double contact_angle = 0;  // delta_i, rad
};

struct WheelSample {
  double t = 0;  // s
  std::array<WheelValues, 4> wheels{};
};
using WheelHistory = std::vector<WheelSample>;

// The plotted part of a sample's diagnostics (the sample must carry them).
WheelSample wheelSample(const NonlinearSample& s);

// The columns the run export appends per wheel i = 1..4, named as core's nonlinear CSV
// (nonlinear_csv.hpp) so a script reads either file: F_la_i, gamma_lo_i, gamma_la_i,
// gamma_sp_i, sat_i, delta_i, each dimensioned one with its unit ("F_la_1 [lbf]"). Forces in lbf
// or N, spin creepage in 1/ft or 1/m, angles in rad.
void writeWheelCsvHeader(std::ostream& out, UnitSystem units);
void writeWheelCsvValues(std::ostream& out, const WheelSample& w, UnitSystem units);

}  // namespace rrw::ui
