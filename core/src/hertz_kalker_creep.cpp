// HertzKalkerCreep: per-wheel creep coefficients at the current contact (NLINMOD CREEP, FAST1).
#include <cmath>
#include <stdexcept>

#include "rrw/contact_mechanics.hpp"

namespace rrw {

HertzKalkerCreep::HertzKalkerCreep(const Parameters& p, double wheel_profile_curvature)
    : youngs_modulus_(p.youngs_modulus),
      poisson_ratio_(p.poisson_ratio),
      crown_radius_(p.rail_crown_radius),
      wheel_profile_curvature_(wheel_profile_curvature) {
  if (!(std::isfinite(youngs_modulus_) && youngs_modulus_ > 0))
    throw InputError("youngs_modulus must be finite and > 0 for the Hertz/Kalker creep model");
  if (!(poisson_ratio_ >= 0 && poisson_ratio_ <= 0.5))
    throw InputError("poisson_ratio must lie in [0, 0.5] for the Hertz/Kalker creep model");
  if (!(std::isfinite(crown_radius_) && crown_radius_ > 0))
    throw InputError("rail_crown_radius must be finite and > 0 for the Hertz/Kalker creep model");
  if (!std::isfinite(wheel_profile_curvature_))
    throw InputError("the wheel profile curvature must be finite");
}

CreepCoefficients HertzKalkerCreep::at(const WheelContact& contact, double normal_load) const {
  if (std::isnan(normal_load)) throw std::domain_error("normal load is NaN");
  if (normal_load <= 0) return {0, 0, 0, 0};  // a lifted wheel has no contact patch
  return atCurvatures(wheelRollerCurvatures(contact, wheel_profile_curvature_, crown_radius_),
                      normal_load);
}

CreepCoefficients HertzKalkerCreep::atCurvatures(const PrincipalCurvatures& k,
                                                 double normal_load) const {
  if (std::isnan(normal_load)) throw std::domain_error("normal load is NaN");
  if (normal_load <= 0) return {0, 0, 0, 0};
  const ContactEllipse e = hertzEllipse(k, normal_load, youngs_modulus_, poisson_ratio_);
  const KalkerCoefficients c = kalkerCoefficients(e.a / e.b, poisson_ratio_);
  // FAST1: G = 2/(1/G1 + 1/G2) = E/(2 (1 + nu)) for one material. The listing's inputs are
  // damaged: "E1 = 30.06" is 30.E6 psi read by the OCR (30.06 psi would make the ellipse 100
  // times too large), and "PERCENT = 0.30" scales f11..f33 by 30% where NLINMOD's results use
  // the 100% values times the creep factor (Table 5 lists 100%; the thesis used 70%). This
  // class returns 100%; the caller applies Parameters::creep_factor.
  const double shear_modulus = youngs_modulus_ / (2.0 * (1.0 + poisson_ratio_));
  return creepCoefficients(e, shear_modulus, c);
}

}  // namespace rrw
