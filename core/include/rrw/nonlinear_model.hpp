// The nonlinear 3-degree-of-freedom truck-on-rollers model (thesis 3.3-3.4; NLINMOD's CALCNL):
// the equations of motion 3.4.5-3.4.7 as a pure function of (model, speed, state, slider state).
//
//   M q'' + D_s q' + K_s q = Q_contact(q, q') - 4 M_bear e_w
//
// with M the linear model's mass matrix (the same inertia terms), K_s and D_s the yaw and warp
// springs and dampers of 3.4.6-3.4.7, Q_contact the normal-force, creep and gravitational terms
// (nonlinear_forces.hpp) and M_bear the bearing friction (bearing_friction.hpp).
#pragma once

#include <Eigen/Core>
#include <array>

#include "rrw/bearing_friction.hpp"
#include "rrw/contact_creep_source.hpp"
#include "rrw/contact_geometry.hpp"
#include "rrw/nonlinear_forces.hpp"
#include "rrw/parameters.hpp"
#include "rrw/state.hpp"

namespace rrw {

struct NonlinearOptions {
  bool saturation = true;  // Shen-Hedrick-Elkins creep force saturation
  bool bearing_friction = true;  // Davila's slider in the bearings
  // Reproduce NLINMOD as printed where this program corrects it: contact forces and bearing
  // moment frozen over each RK4 step (CALCNL once per step), BEAR's signs (which feed energy in),
  // the bearing moment in both 3.4.6 and 3.4.7, and CREEP's r >= 3 saturation branch. The
  // geometry's own listing choices (interpolation, roller radius conversion) belong to the
  // geometry source.
  bool listing_mode = false;
};

// Holds references: the geometry and creep source must outlive the model.
class NonlinearModel {
 public:
  // Throws InputError when the mass matrix is not positive definite. The parameter set is not
  // otherwise checked (tests run it with creep or loads switched off).
  NonlinearModel(const Parameters& p, const WheelRailGeometry& geometry,
                 const CreepCoefficientSource& creep, NonlinearOptions options = {});

  const Parameters& parameters() const { return p_; }
  const WheelRailGeometry& geometry() const { return *geometry_; }
  const CreepCoefficientSource& creep() const { return *creep_; }
  const NonlinearOptions& options() const { return options_; }
  const BearingSlider& slider() const { return slider_; }
  const Eigen::Matrix3d& mass() const { return mass_; }
  // Yaw and warp springs and dampers, q = (x_T, theta_T, theta_w) (3.4.6-3.4.7).
  const Eigen::Matrix3d& suspensionStiffness() const { return stiffness_; }
  const Eigen::Matrix3d& suspensionDamping() const { return damping_; }
  // M^-1, from a Cholesky factorisation of the (symmetric positive definite) mass matrix.
  const Eigen::Matrix3d& massInverse() const { return mass_inverse_; }

 private:
  Parameters p_;
  const WheelRailGeometry* geometry_;
  const CreepCoefficientSource* creep_;
  NonlinearOptions options_;
  BearingSlider slider_;
  Eigen::Matrix3d mass_, stiffness_, damping_, mass_inverse_;
};

struct WheelDiagnostics {
  WheelContact contact;  // radii and contact angle at this evaluation
  Creepage creepage;
  ContactForces forces;  // after saturation
  double saturation_ratio = 0;  // r = |F_linear| / (mu N); 0 with saturation off
  bool flange_contact = false;  // contact angle >= the geometry's flange contact angle
};

struct Derivatives {
  State dq = State::Zero();
  std::array<WheelDiagnostics, 4> wheels{};
  double roll_front = 0, roll_rear = 0;
  double bearing_moment = 0;  // per bearing, N m, as it enters the equations (-4 M)
  // A wheelset is past the geometry's range: the contact was taken at the range's end (a
  // continuous extension, so that an integrator can locate the crossing), and the run must stop.
  bool out_of_range = false;
  bool flange_contact = false;  // any wheel
};

// The generalised forces on (x_T, theta_T, theta_w): contact (3.4.5-3.4.7 right-hand sides) and
// bearing friction. `out` receives the per-wheel diagnostics (its dq is left untouched).
Eigen::Vector3d appliedForces(const NonlinearModel& m, double speed, const State& q,
                              const SliderState& slider, Derivatives& out);

// q' from generalised forces: the kinematic rows, and M^-1 (Q - K_s q - D_s q') (3.4.5-3.4.7).
State stateDerivative(const NonlinearModel& m, const State& q, const Eigen::Vector3d& forces);

// Both together: the full right-hand side with diagnostics. Speed must be > 0 (the creepages go
// as 1/V); callers check it (the integrators return a status).
Derivatives derivatives(const NonlinearModel& m, double speed, const State& q,
                        const SliderState& slider);

// Mechanical energy of the truck: kinetic, suspension springs' and bearing springs' (J). With
// creep and normal forces absent it can only fall (the dissipativity test).
double mechanicalEnergy(const NonlinearModel& m, const State& q, const SliderState& slider);

}  // namespace rrw
