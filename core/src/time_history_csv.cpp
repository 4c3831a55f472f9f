#include <iomanip>

#include "rrw/time_history_csv.hpp"

namespace rrw {

void writeTimeHistoryCsv(std::ostream& out, const TimeHistory& h, UnitSystem units) {
  const double len = 1.0 / toSiFactor(Dimension::Length, units);
  out << "t,x,xdot,yaw,yawdot,warp,warpdot\n" << std::setprecision(10);
  for (const Sample& s : h) {
    out << s.t << ',' << s.q[kX] * len << ',' << s.q[kXDot] * len << ',' << s.q[kYaw] << ','
        << s.q[kYawDot] << ',' << s.q[kWarp] << ',' << s.q[kWarpDot] << '\n';
  }
}

void writeRootLocusCsv(std::ostream& out, const std::vector<ModalAnalysis>& locus,
                       UnitSystem units) {
  const double spd = 1.0 / toSiFactor(Dimension::Speed, units);
  out << "speed,mode,re,im,zeta,wn\n" << std::setprecision(10);
  for (const ModalAnalysis& m : locus)
    for (std::size_t i = 0; i < m.modes.size(); ++i) {
      const Mode& mode = m.modes[i];
      out << m.speed * spd << ',' << i << ',' << mode.eigenvalue.real() << ','
          << mode.eigenvalue.imag() << ',' << mode.damping_ratio << ',' << mode.natural_frequency
          << '\n';
    }
}

}  // namespace rrw
