// The 3D view's wheel indicators for nonlinear runs (ui/view3d/nonlinear_indicators): the
// per-wheel lateral forces against a hand calculation and against the model's own equation 3.4.5,
// the flange-contact wheel against the geometry, mirror symmetry, and that the bearing sliders'
// anchors (which the run's samples do not hold) do not change what is shown.
#include <QtTest>
#include <cmath>

#include "rrw/presets.hpp"
#include "view3d/nonlinear_indicators.hpp"

namespace {

using rrw::ui::NonlinearIndicators;
using rrw::ui::PerWheelFlag;

constexpr double kSpeed = 6.05;  // m/s (19.85 ft/s, the thesis's rig speed)

rrw::State moving() {
  rrw::State q = rrw::State::Zero();
  q[rrw::kX] = 0.0012;
  q[rrw::kXDot] = 0.03;
  q[rrw::kYaw] = 0.002;
  q[rrw::kYawDot] = -0.05;
  q[rrw::kWarp] = -0.001;
  q[rrw::kWarpDot] = 0.04;
  return q;
}

// The cone with constant creep coefficients: the geometry the hand calculations are made on (the
// GUI's default, core's GeometryChoice{}, is the Appendix C table with Hertz/Kalker creep).
const rrw::GeometryChoice kCone{rrw::GeometryKind::Conical, rrw::kDefaultFlangeClearance,
                                rrw::CreepKind::Constant};

}  // namespace

class TestNonlinearIndicators : public QObject {
  Q_OBJECT

  rrw::Parameters p_ = rrw::thesisParameterSet().values;

 private slots:
  void normalForcesMatchAHandCalculation() {
    // Creep off: only the normal forces' lateral components remain, -N tan(delta + phi) on the
    // left wheel and +N tan(delta - phi) on the right (3.4.5), with the cone's delta = atan(lambda)
    // and its roll phi = lambda y / a (3.2.1-3.2.8 and the conical geometry's roll).
    rrw::Parameters p = p_;
    p.creep_factor = 0;
    const NonlinearIndicators model(p, kSpeed, {}, kCone);
    rrw::State q = rrw::State::Zero();
    q[rrw::kX] = 0.002;  // both wheelsets 2 mm towards +y
    const auto w = model.at(q);
    QVERIFY(w.lateral_force);
    const double N = p.load_per_wheel, lambda = p.conicity;
    const double delta = std::atan(lambda), phi = lambda * 0.002 / p.half_gauge;
    const double left = -N * std::tan(delta + phi), right = N * std::tan(delta - phi);
    const auto& f = *w.lateral_force;
    for (std::size_t ws = 0; ws < 2; ++ws) {
      QVERIFY2(std::abs(f[2 * ws] - left) < 1e-9 * N, qPrintable(QString::number(f[2 * ws])));
      QVERIFY2(std::abs(f[2 * ws + 1] - right) < 1e-9 * N,
               qPrintable(QString::number(f[2 * ws + 1])));
    }
    // By hand: N = 25.9 lbf = 115.209 N, a = 0.5 ft, phi = 0.05 x 2 mm / 152.4 mm = 0.656 mrad:
    // -115.209 tan(0.049958 + 0.000656) = -5.836 N and 115.209 tan(0.049958 - 0.000656) = 5.685 N.
    QVERIFY2(std::abs(f[0] + 5.836) < 0.001 && std::abs(f[1] - 5.685) < 0.001,
             qPrintable(QStringLiteral("%1, %2").arg(f[0]).arg(f[1])));
    QCOMPARE(w.flange_contact, (PerWheelFlag{false, false, false, false}));
  }

  void theFourForcesAddUpToTheModelsLateralEquation() {
    // 3.4.5: M q'' + D q' + K q = Q; the lateral row of Q has no bearing moment, so the four
    // wheels' forces must sum to it, rebuilt here from the model's own derivative.
    const NonlinearIndicators model(p_, kSpeed);
    const rrw::State q = moving();
    const rrw::Derivatives d = rrw::derivatives(model.model(), kSpeed, q, {q[rrw::kWarp]});
    const Eigen::Vector3d pos(q[rrw::kX], q[rrw::kYaw], q[rrw::kWarp]);
    const Eigen::Vector3d vel(q[rrw::kXDot], q[rrw::kYawDot], q[rrw::kWarpDot]);
    const Eigen::Vector3d acc(d.dq[rrw::kXDot], d.dq[rrw::kYawDot], d.dq[rrw::kWarpDot]);
    const Eigen::Vector3d Q = model.model().mass() * acc +
                              model.model().suspensionStiffness() * pos +
                              model.model().suspensionDamping() * vel;
    const auto f = rrw::ui::wheelLateralForces(p_, d);
    const double sum = f[0] + f[1] + f[2] + f[3];
    QVERIFY2(std::abs(sum - Q[0]) < 1e-9 * std::max(1.0, std::abs(Q[0])),
             qPrintable(QStringLiteral("sum %1, equation 3.4.5 %2").arg(sum).arg(Q[0])));
    // Not a trivial balance: the truck is being pushed sideways, by forces of tens of newtons.
    QVERIFY(std::abs(Q[0]) > 1.0);
    QVERIFY(std::abs(f[0]) > 5.0);
  }

  void mirroredStateMirrorsTheIndicators() {
    const NonlinearIndicators model(p_, kSpeed);
    const rrw::State q = moving();
    const auto w = model.at(q), m = model.at(-q);
    // Mirroring y swaps left and right wheels and reverses lateral forces.
    for (std::size_t ws = 0; ws < 2; ++ws) {
      const double scale = std::max(1.0, std::abs((*w.lateral_force)[2 * ws]));
      QVERIFY(std::abs((*m.lateral_force)[2 * ws] + (*w.lateral_force)[2 * ws + 1]) < 1e-9 * scale);
      QVERIFY(std::abs((*m.lateral_force)[2 * ws + 1] + (*w.lateral_force)[2 * ws]) < 1e-9 * scale);
    }
  }

  void slidersAnchorsDoNotChangeWhatIsShown() {
    const NonlinearIndicators model(p_, kSpeed);
    const rrw::State q = moving();
    const auto shown = model.at(q);
    for (double offset : {-0.02, 0.003, 0.02}) {
      const rrw::SliderState anchor{q[rrw::kWarp] + offset};
      const rrw::Derivatives d = rrw::derivatives(model.model(), kSpeed, q, anchor);
      QCOMPARE(rrw::ui::wheelLateralForces(p_, d), *shown.lateral_force);
      QCOMPARE(rrw::ui::flangeContacts(model.model(), q, d), shown.flange_contact);
      // ... though the anchors do change the motion (the bearing moment in 3.4.7).
      const rrw::Derivatives relaxed = rrw::derivatives(model.model(), kSpeed, q, {q[rrw::kWarp]});
      QVERIFY(d.bearing_moment != 0);
      QVERIFY(d.dq[rrw::kWarpDot] != relaxed.dq[rrw::kWarpDot]);
    }
  }

  void conicalFlangeIsTheEndOfTheRangeOnThatWheelsSide() {
    const NonlinearIndicators model(p_, kSpeed, {}, kCone);
    const double edge = model.model().geometry().maxLateral();
    QVERIFY(std::abs(edge - 0.685 / 5 * 0.0254) < 1e-12);  // the default flange clearance
    const double arm = 0.0005;
    rrw::State q = rrw::State::Zero();
    q[rrw::kYaw] = std::asin(arm / p_.half_wheelbase);
    q[rrw::kX] = edge - arm;  // leading wheelset at +edge, trailing 1 mm short
    QCOMPARE(model.at(q).flange_contact, (PerWheelFlag{true, false, false, false}));
    QCOMPARE(model.at(-q).flange_contact, (PerWheelFlag{false, true, false, false}));
    q[rrw::kYaw] = -q[rrw::kYaw];  // now the trailing wheelset is at the edge
    QCOMPARE(model.at(q).flange_contact, (PerWheelFlag{false, false, true, false}));
    q[rrw::kX] = edge - arm - 1e-5;  // 10 um short of the flange: no contact
    QCOMPARE(model.at(q).flange_contact, (PerWheelFlag{false, false, false, false}));
  }

  void tableFlangeIsTheContactAngle() {
    rrw::GeometryChoice g;
    g.kind = rrw::GeometryKind::ContactTable;
    const NonlinearIndicators model(p_, kSpeed, {}, g);
    const rrw::WheelRailGeometry& geo = model.model().geometry();
    // The first lateral position, in 10 um steps, where the left wheel's contact angle reaches the
    // geometry's flange contact angle: the Appendix C table's flange jump near 0.685 in full size.
    double y = 0;
    while (y < geo.maxLateral() && geo.at(y).contact.left.contact_angle < geo.flangeContactAngle())
      y += 1e-5;
    QVERIFY(y < geo.maxLateral() - 2e-6);  // inside the range: the angle, not the range end
    QVERIFY2(std::abs(y / 0.0254 * 5 - 0.685) < 0.02, qPrintable(QString::number(y)));
    rrw::State q = rrw::State::Zero();
    q[rrw::kX] = y;
    QCOMPARE(model.at(q).flange_contact, (PerWheelFlag{true, false, true, false}));
    QCOMPARE(model.at(-q).flange_contact, (PerWheelFlag{false, true, false, true}));
    q[rrw::kX] = y - 1e-5;
    QCOMPARE(model.at(q).flange_contact, (PerWheelFlag{false, false, false, false}));
    // The flanging wheel is pushed back by its normal force's lateral component, -N tan(delta_1 +
    // phi) (3.4.5), delta_1 past the flange angle: creep off, that is all of its lateral force.
    rrw::Parameters noCreep = p_;
    noCreep.creep_factor = 0;
    const NonlinearIndicators normalOnly(noCreep, kSpeed, {}, g);
    q[rrw::kX] = y;
    const rrw::WheelsetContact c = geo.at(y).contact;
    const double expected = -p_.load_per_wheel * std::tan(c.left.contact_angle + c.roll_angle);
    const double f1 = (*normalOnly.at(q).lateral_force)[0];
    QVERIFY2(std::abs(f1 - expected) < 1e-9 * p_.load_per_wheel,
             qPrintable(QStringLiteral("%1 vs %2").arg(f1).arg(expected)));
    QVERIFY(f1 < -p_.load_per_wheel * std::tan(geo.flangeContactAngle()) * 0.9);
  }

  void noSourceWithoutSpeed() {
    QVERIFY(!rrw::ui::nonlinearIndicatorSource(p_, 0.0));
    QVERIFY(rrw::ui::nonlinearIndicatorSource(p_, kSpeed));
  }
};

QTEST_MAIN(TestNonlinearIndicators)
#include "test_nonlinear_indicators.moc"
