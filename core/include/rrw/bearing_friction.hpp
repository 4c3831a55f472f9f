// Coulomb friction in the truck's bearings by Davila's slider model (thesis 3.4, Figures 9-10;
// Davila 1986): a spring of stiffness K_bear in series with a Coulomb slider that breaks away at
// M_break. The slider's anchor alpha is history, not state: it moves only when a step is
// accepted, never inside an integrator's trial stages.
//
// Corrected model (the default). The bearing resists the warp angle theta_w, the relative
// rotation of sideframes and bolster, the coordinate on which K_w and D_w act (they enter only
// 3.4.7). Moment M = clamp(K_bear (theta_w - alpha), -M_break, M_break), entering the warp
// equation as -4 M. After an accepted step, if the spring is stretched past break-away the anchor
// is dragged along: alpha = theta_w - sign(theta_w - alpha) M_break / K_bear (a Jenkins element).
// Then 4 E(theta_w - alpha), E(s) the clamped spring's energy, is a storage function: inside a
// step the moment is conservative, and every anchor move releases E - M_break^2/(2 K_bear) >= 0.
//
// As printed (NLINMOD BEAR and CALCNL; the thesis-listing mode): M = K_bear (alpha - theta_w),
// the anchor reset uses sign(d theta_w / dt), and -4 M enters both 3.4.6 and 3.4.7. Sliding, this
// gives -4 M = +4 M_break sign(d theta_w / dt): a moment along the motion, which feeds energy
// in; stuck, it is a negative spring of -4 K_bear.
#pragma once

#include "rrw/parameters.hpp"

namespace rrw {

struct SliderState {
  double anchor = 0;  // alpha, rad
};

struct BearingSlider {
  double stiffness = 0;  // K_bear = bearing_stiffness_factor (K_w + K_theta), N m/rad
  double breakaway = 0;  // M_break, N m
};
BearingSlider bearingSlider(const Parameters& p);

// Corrected: the bearing's moment resisting warp, |M| <= M_break. Zero for a zero-stiffness
// slider (no spring to carry the friction).
double bearingMoment(const BearingSlider& b, double warp, const SliderState& s);
// Corrected anchor update, once per accepted step at the step's end state.
SliderState acceptSliderStep(const BearingSlider& b, double warp, SliderState s);
// 4 E(theta_w - alpha): the energy stored in the four bearings' springs, J.
double bearingEnergy(const BearingSlider& b, double warp, const SliderState& s);

// As printed in BEAR: update first (with the warp rate's sign), then M = K_bear (alpha - theta).
SliderState listingSliderUpdate(const BearingSlider& b, double warp, double warp_rate,
                                SliderState s);
double listingBearingMoment(const BearingSlider& b, double warp, const SliderState& s);

}  // namespace rrw
