// Wheel/roller contact geometry of one wheelset as a function of its lateral displacement: the
// interface between the nonlinear model and its geometry sources (the thesis's WHRAILA1 lookup
// table, Appendix C; or the linear model's coned wheel on a crowned roller, 3.2.1-3.2.8).
//
// Conventions (thesis 3.2-3.4 and NLINMOD LOOKUP): a positive lateral displacement moves the
// wheelset towards its LEFT wheel's flange, so the left rolling radius grows. Wheels are numbered
// as in the thesis: 1 = front left, 2 = front right, 3 = rear left, 4 = rear right.
#pragma once

#include <array>
#include <string>

namespace rrw {

struct WheelContact {
  double wheel_radius = 0;  // r_i: rolling radius of the wheel at the contact point, m
  double roller_radius = 0;  // R_i: rolling radius of the roller at the contact point, m
  double contact_angle = 0;  // delta_i: angle between contact plane and axle centreline, rad
};

struct WheelsetContact {
  WheelContact left, right;
  double roll_angle = 0;  // phi: wheelset roll angle with respect to the horizontal plane, rad
};

enum class GeometryStatus {
  Ok,
  OutOfRange,  // past the geometry's last entry: flange climb / derailment
};

struct GeometrySample {
  GeometryStatus status = GeometryStatus::Ok;
  WheelsetContact contact;
};

class WheelRailGeometry {
 public:
  virtual ~WheelRailGeometry() = default;
  // Contact of a wheelset displaced laterally by `y` (m, model scale). Never reads outside its
  // data: past the range it returns OutOfRange (and an unspecified contact).
  virtual GeometrySample at(double y) const = 0;
  // Largest |y| (m, model scale) for which at() is Ok.
  virtual double maxLateral() const = 0;
  // The contact angle above which a wheel is taken to be in flange contact, rad.
  virtual double flangeContactAngle() const = 0;
  virtual std::string describe() const = 0;
};

}  // namespace rrw
