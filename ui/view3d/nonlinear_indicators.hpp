// What the 3D view shows on the wheels of a nonlinear run: which wheels are in flange contact and
// the lateral force of each roller on its wheel, evaluated from core's pure right-hand side
// (rrw::derivatives, nonlinear_model.hpp) at the state on screen.
//
// The run's samples hold t and the state only, not the bearing sliders' anchors. Nothing shown
// here depends on them: the per-wheel contact, creepages and forces are computed from the state
// alone, and the bearing moment enters only the warp equation's total (appliedForces adds it after
// the wheels). The anchors are therefore taken relaxed at the displayed warp angle, and
// test_nonlinear_indicators checks that other anchors give the same indicators.
//
// Linear runs get no indicators: the linear model (3.4.8-3.4.10) has no flange and no per-wheel
// forces, only stiffness and damping matrices of the whole truck, so there is nothing of its own
// to draw per wheel.
#pragma once

#include <memory>

#include "rrw/nonlinear_setup.hpp"
#include "view3d/truck_view.hpp"

namespace rrw::ui {

// Lateral (+y) force of the roller on each wheel, N (L of the L/V ratio): the wheel's share of the
// right-hand side of 3.4.5, i.e. the lateral component of its normal force (-N tan(delta_1 +
// phi_12) for wheel 1, +N tan(delta_2 - phi_12) for wheel 2, and so on: normalForceLateral), its
// lateral creep force F_la cos(delta +- phi), and its longitudinal creep force through the
// wheelset's roll, F_lo sin(phi). The four add up to the contact part of 3.4.5's lateral force.
PerWheel wheelLateralForces(const Parameters& p, const Derivatives& d);

// Flange contact as the view shows it: core's per-wheel flag (contact angle at or above the
// geometry's flange contact angle: the Appendix C table's flange), or the wheelset within 1 um of
// the end of the geometry's lateral range on that wheel's side (the conical geometry has no
// flange angle; its range ends at the flange clearance, where the flange strikes and the run
// stops). A positive displacement moves a wheelset towards its left wheel (1 or 3), on +y.
PerWheelFlag flangeContacts(const NonlinearModel& m, const State& q, const Derivatives& d);

// The nonlinear model of one run, built once, evaluated per displayed state.
class NonlinearIndicators {
 public:
  // The options and geometry the GUI's nonlinear runs use (ui/model/run_request.cpp runModel).
  NonlinearIndicators(const Parameters& p, double speed, const NonlinearOptions& o = {},
                      const GeometryChoice& g = {});

  WheelIndicators at(const State& q) const;
  const NonlinearModel& model() const { return *setup_.model; }

 private:
  NonlinearSetup setup_;
  double speed_;
};

// A source for TruckView::setWheelIndicatorSource; empty (no indicators) when the speed is not
// positive (the creepages go as 1/V) or the model cannot be built from `p`.
WheelIndicatorSource nonlinearIndicatorSource(const Parameters& p, double speed,
                                              const NonlinearOptions& o = {},
                                              const GeometryChoice& g = {});

}  // namespace rrw::ui
