#include "rrw/nonlinear_model.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "rrw/linear_model.hpp"

namespace rrw {

NonlinearModel::NonlinearModel(const Parameters& p, const WheelRailGeometry& geometry,
                               const CreepCoefficientSource& creep, NonlinearOptions options)
    : p_(p), geometry_(&geometry), creep_(&creep), options_(options), slider_(bearingSlider(p)) {
  // The mass matrix does not depend on speed: any admissible speed gives it.
  mass_ = linearMatrices(p, 1.0).mass;
  const Eigen::LLT<Eigen::Matrix3d> llt(mass_);
  if (llt.info() != Eigen::Success)
    throw InputError(
        "nonlinear model: the mass matrix is not positive definite (check masses "
        "and inertias)");
  mass_inverse_ = llt.solve(Eigen::Matrix3d::Identity());
  const double Kt = p.yaw_stiffness, Kw = p.warp_stiffness;
  const double Dt = p.yaw_damping, Dw = p.warp_damping;
  // 3.4.6-3.4.7: K_theta acts on theta_T + theta_w, K_w on theta_w (and the dampers alike).
  stiffness_ << 0, 0, 0, 0, Kt, Kt, 0, Kt, Kt + Kw;
  damping_ << 0, 0, 0, 0, Dt, Dt, 0, Dt, Dt + Dw;
}

namespace {

WheelsetContact lookup(const WheelRailGeometry& g, double y, bool& out_of_range) {
  GeometrySample s = g.at(y);
  if (s.status == GeometryStatus::Ok) return s.contact;
  out_of_range = true;
  const double edge = g.maxLateral();
  s = g.at(std::isnan(y) ? 0.0 : std::copysign(edge, y));
  return s.contact;
}

}  // namespace

Eigen::Vector3d appliedForces(const NonlinearModel& m, double V, const State& q,
                              const SliderState& slider, Derivatives& out) {
  const Parameters& p = m.parameters();
  const NonlinearOptions& o = m.options();
  const WheelsetPositions y = wheelsetPositions(p, q);
  out.out_of_range = false;
  const TruckContact c = truckContact(lookup(m.geometry(), y.front, out.out_of_range),
                                      lookup(m.geometry(), y.rear, out.out_of_range));
  out.roll_front = c.roll_front;
  out.roll_rear = c.roll_rear;

  const ContactTrig trig = contactTrig(c);
  const auto gamma = creepages(p, V, q, c, trig);
  const double N = p.load_per_wheel;
  const double limit = p.friction_coefficient * N;
  const double flangeAngle = m.geometry().flangeContactAngle();
  std::array<ContactForces, 4> F;
  out.flange_contact = false;
  for (std::size_t i = 0; i < 4; ++i) {
    const CreepCoefficients f100 = m.creep().atWithCosine(c.wheels[i], trig.cos_contact[i], N);
    const double k = p.creep_factor;
    const ContactForces linear =
        kalkerForces(gamma[i], {k * f100.f11, k * f100.f12, k * f100.f22, k * f100.f33});
    SaturatedForces s{linear, 0.0};
    if (o.saturation)
      s = o.listing_mode ? saturateAsListed(linear, gamma[i], limit) : saturate(linear, limit);
    F[i] = s.forces;
    WheelDiagnostics& d = out.wheels[i];
    d.contact = c.wheels[i];
    d.creepage = gamma[i];
    d.forces = s.forces;
    d.saturation_ratio = s.ratio;
    d.flange_contact = c.wheels[i].contact_angle >= flangeAngle;
    out.flange_contact = out.flange_contact || d.flange_contact;
  }
  Eigen::Vector3d Q = contactGeneralisedForces(p, q, c, trig, F);

  out.bearing_moment = 0;
  if (o.bearing_friction) {
    if (o.listing_mode) {
      // CALCNL: -4 MBEAR in RIGHT2 and RIGHT3 (3.4.6 and 3.4.7), MBEAR = K (ALPHA - THETA).
      out.bearing_moment = listingBearingMoment(m.slider(), q[kWarp], slider);
      Q[1] -= 4 * out.bearing_moment;
    } else {
      out.bearing_moment = bearingMoment(m.slider(), q[kWarp], slider);
    }
    Q[2] -= 4 * out.bearing_moment;
  }
  return Q;
}

State stateDerivative(const NonlinearModel& m, const State& q, const Eigen::Vector3d& Q) {
  const Eigen::Vector3d pos(q[kX], q[kYaw], q[kWarp]);
  const Eigen::Vector3d vel(q[kXDot], q[kYawDot], q[kWarpDot]);
  const Eigen::Vector3d acc =
      m.massInverse() * (Q - m.suspensionStiffness() * pos - m.suspensionDamping() * vel);
  State dq;
  dq << vel[0], acc[0], vel[1], acc[1], vel[2], acc[2];
  return dq;
}

Derivatives derivatives(const NonlinearModel& m, double speed, const State& q,
                        const SliderState& slider) {
  Derivatives d;
  const Eigen::Vector3d Q = appliedForces(m, speed, q, slider, d);
  d.dq = stateDerivative(m, q, Q);
  return d;
}

double mechanicalEnergy(const NonlinearModel& m, const State& q, const SliderState& slider) {
  const Eigen::Vector3d pos(q[kX], q[kYaw], q[kWarp]);
  const Eigen::Vector3d vel(q[kXDot], q[kYawDot], q[kWarpDot]);
  double e = 0.5 * vel.dot(m.mass() * vel) + 0.5 * pos.dot(m.suspensionStiffness() * pos);
  if (m.options().bearing_friction) e += bearingEnergy(m.slider(), q[kWarp], slider);
  return e;
}

}  // namespace rrw
