#include "rrw/contact_conical_geometry.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace rrw {

ConicalGeometry::ConicalGeometry(const Parameters& p, double flange_clearance)
    : r0_(p.wheel_radius),
      rr0_(p.roller_radius),
      slope_r_(p.conicity),
      // 3.2.5-3.2.8: the crowned roller's radius moves by R_c lambda^2 / a per unit lateral shift.
      slope_R_(p.rail_crown_radius * p.conicity * p.conicity / p.half_gauge),
      // The conicity is the cone's slope, tan(delta); for lambda = 0.05, atan differs from
      // lambda by 0.08%.
      delta_(std::atan(p.conicity)),
      half_gauge_(p.half_gauge),
      clearance_(flange_clearance) {
  if (!std::isfinite(flange_clearance) || flange_clearance <= 0)
    throw InputError("conical geometry: the flange clearance must be a finite length > 0");
  if (!(p.half_gauge > 0)) throw InputError("conical geometry: half_gauge must be > 0");
}

GeometrySample ConicalGeometry::at(double y) const {
  GeometrySample s;
  if (!(std::abs(y) <= clearance_)) {  // also catches NaN
    s.status = GeometryStatus::OutOfRange;
    return s;
  }
  WheelsetContact& c = s.contact;
  // 3.2.1-3.2.8 with y the wheelset's own lateral position (x_T +- l1 theta_T).
  c.left = {r0_ + slope_r_ * y, rr0_ + slope_R_ * y, delta_};
  c.right = {r0_ - slope_r_ * y, rr0_ - slope_R_ * y, delta_};
  // Small-angle roll from the wheel radii difference across the gauge, as 3.3.15-3.3.18 use it
  // (lambda y / a); the roller radii's smaller share (R_c lambda / a = 1.7%) is left out there too.
  c.roll_angle = (c.left.wheel_radius - c.right.wheel_radius) / (2 * half_gauge_);
  return s;
}

double ConicalGeometry::flangeContactAngle() const { return std::numbers::pi / 2; }

std::string ConicalGeometry::describe() const {
  std::ostringstream s;
  s << "coned wheel (conicity " << slope_r_ << ") on crowned roller (3.2.1-3.2.8), flange "
    << "clearance " << clearance_ * 1000 << " mm (" << clearance_ / 0.3048 << " ft)";
  return s.str();
}

}  // namespace rrw
