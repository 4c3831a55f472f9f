#include "rrw/bearing_friction.hpp"

#include <algorithm>
#include <cmath>

namespace rrw {

BearingSlider bearingSlider(const Parameters& p) {
  // 3.4: K_bear is a multiple (100, after Heller et al. 1977) of the warp equation's stiffness.
  return {p.bearing_stiffness_factor * (p.warp_stiffness + p.yaw_stiffness),
          p.bearing_breakaway_moment};
}

double bearingMoment(const BearingSlider& b, double warp, const SliderState& s) {
  if (!(b.stiffness > 0)) return 0.0;
  return std::clamp(b.stiffness * (warp - s.anchor), -b.breakaway, b.breakaway);
}

SliderState acceptSliderStep(const BearingSlider& b, double warp, SliderState s) {
  if (!(b.stiffness > 0)) return s;
  const double stretch = warp - s.anchor;
  const double limit = b.breakaway / b.stiffness;
  if (std::abs(stretch) > limit) s.anchor = warp - std::copysign(limit, stretch);
  return s;
}

double bearingEnergy(const BearingSlider& b, double warp, const SliderState& s) {
  if (!(b.stiffness > 0)) return 0.0;
  const double x = std::abs(warp - s.anchor), limit = b.breakaway / b.stiffness;
  // Energy of the clamped spring: quadratic inside break-away, then M_break per radian.
  const double e =
      x <= limit ? 0.5 * b.stiffness * x * x : b.breakaway * x - 0.5 * b.breakaway * limit;
  return 4.0 * e;
}

SliderState listingSliderUpdate(const BearingSlider& b, double warp, double warp_rate,
                                SliderState s) {
  if (!(b.stiffness > 0)) return s;
  // BEAR: IF (|STIFF (ALPHA - THETA)| >= MBREAK) ALPHA = THETA - SIGN(1, THETA0) MBREAK/STIFF,
  // THETA0 being the warp rate Q(6). Fortran's SIGN(1, 0) is +1.
  if (std::abs(b.stiffness * (s.anchor - warp)) >= b.breakaway)
    s.anchor = warp - (warp_rate >= 0 ? 1.0 : -1.0) * b.breakaway / b.stiffness;
  return s;
}

double listingBearingMoment(const BearingSlider& b, double warp, const SliderState& s) {
  return b.stiffness * (s.anchor - warp);
}

}  // namespace rrw
