// Where the nonlinear model gets each wheel's creep coefficients at each evaluation: constant
// (the linear model's f11..f33 of the parameter set), or recomputed from the Hertz contact ellipse
// and Kalker's coefficients at the current contact point (NLINMOD's CREEP/FAST1).
#pragma once

#include "rrw/contact_geometry.hpp"
#include "rrw/linear_model.hpp"  // CreepCoefficients
#include "rrw/parameters.hpp"

namespace rrw {

class CreepCoefficientSource {
 public:
  virtual ~CreepCoefficientSource() = default;
  // The 100% coefficients (before creep_factor) of one wheel: f11, f33 in N, f12 in N m,
  // f22 in N m^2, for the wheel's current contact and normal load (N).
  virtual CreepCoefficients at(const WheelContact& contact, double normal_load) const = 0;
  // The same when the caller has cos(contact.contact_angle) at hand (the model's ContactTrig):
  // a source that needs it may skip recomputing it.
  virtual CreepCoefficients atWithCosine(const WheelContact& contact, double cos_contact_angle,
                                         double normal_load) const {
    (void)cos_contact_angle;
    return at(contact, normal_load);
  }
};

// The parameter set's constant f11, f12, f22, f33 (what LINMOD uses).
class ConstantCreepCoefficients final : public CreepCoefficientSource {
 public:
  explicit ConstantCreepCoefficients(const Parameters& p) : c_{p.f11, p.f12, p.f22, p.f33} {}
  CreepCoefficients at(const WheelContact&, double) const override { return c_; }

 private:
  CreepCoefficients c_;
};

}  // namespace rrw
