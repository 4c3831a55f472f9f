// The linear model's contact geometry as a WheelRailGeometry: a coned wheel on a crowned
// cylindrical roller (thesis 3.2.1-3.2.8, Figure 6), with a finite lateral range.
//
// This is the geometry under which the nonlinear model must reproduce the linear one: radii
// linear in the wheelset's lateral position, a constant contact angle (the cone's), and the roll
// angle that the radii difference gives. A cone has no flange: the range ends at the flange
// clearance, where the real flange would be struck.
#pragma once

#include "rrw/contact_geometry.hpp"
#include "rrw/parameters.hpp"

namespace rrw {

// 0.685 in full size / 5: midway in the Appendix C table's flange jump (between XW = 0.68 and
// 0.69 in, where the flanging wheel's contact angle leaps from 0.05 to 0.70 rad), model scale.
inline constexpr double kDefaultFlangeClearance = 0.685 / 5.0 * 0.0254;  // m

class ConicalGeometry final : public WheelRailGeometry {
 public:
  // Throws InputError unless flange_clearance is finite and > 0.
  ConicalGeometry(const Parameters& p, double flange_clearance = kDefaultFlangeClearance);

  GeometrySample at(double y) const override;
  double maxLateral() const override { return clearance_; }
  // A cone is all tread: no contact angle inside the range reaches this.
  double flangeContactAngle() const override;
  std::string describe() const override;

 private:
  double r0_, rr0_, slope_r_, slope_R_, delta_, half_gauge_, clearance_;
};

}  // namespace rrw
