// What the root-locus panels show, computed from a parameter set: the modes over a speed range,
// the hunting mode's trace, the linear critical speed and the thesis's points for the same
// stiffness setup. Plain data, so the plot layer stays a drawing adapter.
#pragma once

#include <optional>
#include <vector>

#include "rrw/modal_analysis.hpp"
#include "rrw/units.hpp"

namespace rrw::ui {

struct ThesisPoint {
  double speed;  // m/s
  double damping_ratio;
  double natural_frequency;  // rad/s
};

struct LocusView {
  double from = 0, to = 0;  // m/s
  std::vector<ModalAnalysis> locus;
  CriticalSpeed critical;
  double currentSpeed = 0;  // m/s, the what-if speed
  std::optional<ModalAnalysis> current;
  std::vector<ThesisPoint> table2;  // experiment, this setup's rows (empty for other setups)
  std::vector<ThesisPoint> table6;  // LINMOD, this setup's rows
  bool showTable2 = true;
  bool showTable6 = true;
  UnitSystem units = UnitSystem::Imperial;
};

// The default speed range: 2-60 ft/s covers Tables 2 and 6 and every Table 8 critical speed.
inline constexpr double kLocusFromFtS = 2.0;
inline constexpr double kLocusToFtS = 60.0;
inline constexpr int kLocusSteps = 175;

LocusView computeLocusView(const Parameters& p, double currentSpeed, UnitSystem units);

}  // namespace rrw::ui
