#include "view3d/nonlinear_indicators.hpp"

#include <cmath>

namespace rrw::ui {
namespace {

// How close to the end of the geometry's range counts as touching the flange: the run locates the
// exit to 1e-12 s, so its last sample sits within nanometres of the end.
constexpr double kFlangeReach = 1e-6;  // m

}  // namespace

PerWheel wheelLateralForces(const Parameters& p, const Derivatives& d) {
  TruckContact c;
  for (std::size_t i = 0; i < 4; ++i) c.wheels[i] = d.wheels[i].contact;
  c.roll_front = d.roll_front;
  c.roll_rear = d.roll_rear;
  const ContactTrig trig = contactTrig(c);
  const double N = p.load_per_wheel;
  PerWheel out{};
  for (std::size_t i = 0; i < 4; ++i) {
    const ContactForces& F = d.wheels[i].forces;
    // 3.4.5: the left wheels' (1, 3) normal forces push towards -y, the right wheels' towards +y.
    const double normal = (i % 2 == 0 ? -1.0 : 1.0) * N * trig.tan_ground[i];
    const double roll = i < 2 ? trig.sin_roll_front : trig.sin_roll_rear;
    out[i] = normal + F.lateral * trig.cos_ground[i] + F.longitudinal * roll;
  }
  return out;
}

PerWheelFlag flangeContacts(const NonlinearModel& m, const State& q, const Derivatives& d) {
  PerWheelFlag out{};
  for (std::size_t i = 0; i < 4; ++i) out[i] = d.wheels[i].flange_contact;
  const WheelsetPositions y = wheelsetPositions(m.parameters(), q);
  const double edge = m.geometry().maxLateral() - kFlangeReach;
  const double ys[2] = {y.front, y.rear};
  for (std::size_t w = 0; w < 2; ++w) {
    if (ys[w] >= edge) out[2 * w] = true;  // left wheel, +y
    if (ys[w] <= -edge) out[2 * w + 1] = true;  // right wheel, -y
  }
  return out;
}

NonlinearIndicators::NonlinearIndicators(const Parameters& p, double speed,
                                         const NonlinearOptions& o, const GeometryChoice& g)
    : setup_(makeNonlinearSetup(p, o, g)), speed_(speed) {}

WheelIndicators NonlinearIndicators::at(const State& q) const {
  // Relaxed anchors: the per-wheel results do not depend on them (see the header).
  const SliderState relaxed{q[kWarp]};
  const Derivatives d = derivatives(*setup_.model, speed_, q, relaxed);
  WheelIndicators w;
  w.flange_contact = flangeContacts(*setup_.model, q, d);
  w.lateral_force = wheelLateralForces(setup_.model->parameters(), d);
  return w;
}

WheelIndicatorSource nonlinearIndicatorSource(const Parameters& p, double speed,
                                              const NonlinearOptions& o, const GeometryChoice& g) {
  if (!(speed > 0)) return {};
  std::shared_ptr<const NonlinearIndicators> model;
  try {
    model = std::make_shared<const NonlinearIndicators>(p, speed, o, g);
  } catch (const InputError&) {
    return {};  // the run itself reports why it could not be computed
  }
  return [model](double, const State& q) { return model->at(q); };
}

}  // namespace rrw::ui
