#include "model/locus_view.hpp"

#include <cmath>

#include "rrw/thesis_tables.hpp"

namespace rrw::ui {

namespace {
// The thesis's stiffnesses are printed to 0.1 lbf ft/rad.
bool sameSetup(const thesis::DampingRow& row, double yaw_lbft, double warp_lbft) {
  return std::abs(row.yaw_stiffness_lbft - yaw_lbft) < 0.05 &&
         std::abs(row.warp_stiffness_lbft - warp_lbft) < 0.05;
}

std::vector<ThesisPoint> rowsFor(std::span<const thesis::DampingRow> rows, double yaw,
                                 double warp) {
  std::vector<ThesisPoint> out;
  for (const auto& row : rows)
    if (sameSetup(row, yaw, warp))
      out.push_back({toSi(row.speed_ft_s, Dimension::Speed, UnitSystem::Imperial),
                     row.damping_ratio, row.natural_frequency_rad_s});
  return out;
}
}  // namespace

LocusView computeLocusView(const Parameters& p, double currentSpeed, UnitSystem units) {
  LocusView v;
  v.units = units;
  v.from = toSi(kLocusFromFtS, Dimension::Speed, UnitSystem::Imperial);
  v.to = toSi(kLocusToFtS, Dimension::Speed, UnitSystem::Imperial);
  v.locus = rootLocus(p, v.from, v.to, kLocusSteps);
  v.critical = linearCriticalSpeed(p, v.from, v.to, 60);
  v.currentSpeed = currentSpeed;
  if (currentSpeed > 0) v.current = analyseModes(p, currentSpeed);
  const double yaw = fromSi(p.yaw_stiffness, Dimension::RotationalStiffness, UnitSystem::Imperial);
  const double warp =
      fromSi(p.warp_stiffness, Dimension::RotationalStiffness, UnitSystem::Imperial);
  v.table2 = rowsFor(thesis::table2Experiment(), yaw, warp);
  v.table6 = rowsFor(thesis::table6Linmod(), yaw, warp);
  return v;
}

}  // namespace rrw::ui
