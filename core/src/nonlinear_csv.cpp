#include "rrw/nonlinear_csv.hpp"

#include <iomanip>

namespace rrw {

void writeNonlinearHistoryCsv(std::ostream& out, const std::vector<NonlinearSample>& h,
                              UnitSystem units, bool diagnostics) {
  const double len = 1.0 / toSiFactor(Dimension::Length, units);
  const double force = 1.0 / toSiFactor(Dimension::Force, units);
  const double moment = 1.0 / toSiFactor(Dimension::Moment, units);
  out << "t,x,xdot,yaw,yawdot,warp,warpdot";
  if (diagnostics) {
    for (int i = 1; i <= 4; ++i)
      for (const char* c : {"delta", "r", "R", "gamma_lo", "gamma_la", "gamma_sp", "F_la", "F_lo",
                            "M_sp", "sat", "flange"})
        out << ',' << c << '_' << i;
    out << ",M_bear";
  }
  out << '\n' << std::setprecision(10);
  for (const NonlinearSample& s : h) {
    out << s.t << ',' << s.q[kX] * len << ',' << s.q[kXDot] * len << ',' << s.q[kYaw] << ','
        << s.q[kYawDot] << ',' << s.q[kWarp] << ',' << s.q[kWarpDot];
    if (diagnostics) {
      for (const WheelDiagnostics& w : s.diagnostics.wheels)
        out << ',' << w.contact.contact_angle << ',' << w.contact.wheel_radius * len << ','
            << w.contact.roller_radius * len << ',' << w.creepage.longitudinal << ','
            << w.creepage.lateral << ',' << w.creepage.spin / len << ',' << w.forces.lateral * force
            << ',' << w.forces.longitudinal * force << ',' << w.forces.spin_moment * moment << ','
            << w.saturation_ratio << ',' << (w.flange_contact ? 1 : 0);
      out << ',' << s.diagnostics.bearing_moment * moment;
    }
    out << '\n';
  }
}

void writeBifurcationCsv(std::ostream& out, const BifurcationDiagram& d, UnitSystem units) {
  const double len = 1.0 / toSiFactor(Dimension::Length, units);
  const double spd = 1.0 / toSiFactor(Dimension::Speed, units);
  out << "sweep,speed,amplitude,frequency,class\n" << std::setprecision(10);
  for (const auto* sweep : {&d.up, &d.down})
    for (const BifurcationPoint& p : *sweep)
      out << (sweep == &d.up ? "up" : "down") << ',' << p.speed * spd << ',' << p.amplitude * len
          << ',' << p.frequency << ',' << huntingClassName(p.cls) << '\n';
}

}  // namespace rrw
