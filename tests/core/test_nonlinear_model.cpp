// The nonlinear model's right-hand side against independent references: the linear model (its
// Jacobian and its response under the conical geometry), mirror symmetry, and the force laws.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "rrw/contact_conical_geometry.hpp"
#include "rrw/decay_fit.hpp"
#include "rrw/linear_model.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/nonlinear_model.hpp"
#include "rrw/nonlinear_simulation.hpp"
#include "rrw/presets.hpp"

using namespace rrw;

namespace {
const double kFt = kMetresPerFoot;
Parameters thesis() { return thesisParameterSet().values; }

StateMatrix jacobianAtCentre(const NonlinearModel& m, double V) {
  StateMatrix J;
  for (int j = 0; j < 6; ++j) {
    const double h = (j % 2 == 0) ? 1e-7 : 1e-6;
    State qp = State::Zero(), qm = State::Zero();
    qp[j] = h;
    qm[j] = -h;
    J.col(j) = (derivatives(m, V, qp, {}).dq - derivatives(m, V, qm, {}).dq) / (2 * h);
  }
  return J;
}

const Mode& hunting(const ModalAnalysis& m) {
  return m.modes.at(static_cast<std::size_t>(m.hunting_mode));
}

std::complex<double> huntingEigenvalue(const StateMatrix& A) {
  Eigen::EigenSolver<StateMatrix> s(A);
  std::complex<double> best(-1e300, 0);
  double bestZeta = 1e300;
  for (int i = 0; i < 6; ++i) {
    const auto e = s.eigenvalues()[i];
    if (e.imag() <= 1e-9) continue;
    const double zeta = -e.real() / std::abs(e);
    if (zeta < bestZeta) bestZeta = zeta, best = e;
  }
  return best;
}
}  // namespace

TEST(NonlinearModel, CentredTruckIsAnEquilibrium) {
  const Parameters p = thesis();
  const ConicalGeometry g(p);
  const ConstantCreepCoefficients c(p);
  const NonlinearModel m(p, g, c);
  const Derivatives d = derivatives(m, 19.85 * kFt, State::Zero(), SliderState{});
  EXPECT_LT(d.dq.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_FALSE(d.out_of_range);
  EXPECT_FALSE(d.flange_contact);
}

TEST(NonlinearModel, MirroredStateGivesMirroredDerivatives) {
  // Left/right symmetry of the truck and the rig: q -> -q maps the right-hand side to its
  // negative, saturation, bearing friction and all.
  const Parameters p = thesis();
  const ConicalGeometry g(p);
  const ConstantCreepCoefficients c(p);
  const NonlinearModel m(p, g, c);
  State q;
  q << 0.002, 0.01, 0.003, -0.02, 0.001, 0.05;
  const SliderState s{0.0004};
  const State a = derivatives(m, 30 * kFt, q, s).dq;
  const State b = derivatives(m, 30 * kFt, -q, SliderState{-s.anchor}).dq;
  EXPECT_LT((a + b).cwiseAbs().maxCoeff(), 1e-9 * a.cwiseAbs().maxCoeff());
}

TEST(NonlinearModel, JacobianUnderConicalGeometryMatchesTheLinearModel) {
  // What the linearisation of 3.4.5-3.4.7 differs from 3.4.8-3.4.10 by, all small: cos(delta)
  // on the creep forces (0.12%), the spin creep forces' share of beta (4 a f12 lambda
  // (1/R_r + 1/R_o), 1.5 lbf ft/rad) and 3.4.9's -4 lambda l1^2 f12/(R_o a) theta_T, which no
  // spin creepage of 3.3.7-3.3.10 produces on a cone. The hunting mode moves by < 3e-4 in zeta.
  const Parameters p = thesis();
  const ConicalGeometry g(p);
  const ConstantCreepCoefficients c(p);
  const NonlinearModel m(p, g, c, {.saturation = false, .bearing_friction = false});
  for (double v : {10.0, 19.85, 30.0, 41.0}) {
    const StateMatrix A = stateMatrix(p, v * kFt);
    const StateMatrix J = jacobianAtCentre(m, v * kFt);
    // Kinematic rows are identities in both.
    for (int r : {0, 2, 4}) EXPECT_LT((J.row(r) - A.row(r)).cwiseAbs().maxCoeff(), 1e-9);
    const auto sj = huntingEigenvalue(J), sa = huntingEigenvalue(A);
    EXPECT_NEAR(-sj.real() / std::abs(sj), -sa.real() / std::abs(sa), 3e-4) << v;
    EXPECT_NEAR(std::abs(sj) / std::abs(sa), 1.0, 2e-4) << v;
  }
}

TEST(NonlinearModel, TheModelsAgreeOnTheHuntingModeAt19_85FtPerS) {
  // The nonlinear model in its linear limit: saturation and bearing friction off, constant creep
  // coefficients, conical geometry, x0 = -0.001 ft. A decaying sinusoid fitted to the nonlinear
  // x(t) against the linear model's hunting eigenvalue (Table 6: 0.077, 11.38 rad/s).
  const Parameters p = thesis();
  const double V = 19.85 * kFt;
  const ModalAnalysis modes = analyseModes(p, V);
  const Mode& lin = hunting(modes);
  const ConicalGeometry g(p);
  const ConstantCreepCoefficients c(p);
  const NonlinearModel m(p, g, c, {.saturation = false, .bearing_friction = false});
  NonlinearRunSettings s;
  s.speed = V;
  s.duration = 10;
  s.initial[kX] = -0.001 * kFt;
  std::vector<double> t, x;
  const auto r = runNonlinear(m, s, SampleSink([&](const Sample& q) {
                                t.push_back(q.t);
                                x.push_back(q.q[kX]);
                                return true;
                              }));
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  DecayFitOptions window;
  window.from = 0.5;
  const DecayFit f = fitDecayingSinusoid(t, x, window);
  EXPECT_NE(f.status, FitStatus::IterationLimit);
  EXPECT_NEAR(f.value.zeta, lin.damping_ratio, 0.002);
  EXPECT_NEAR(f.value.wn / lin.natural_frequency, 1.0, 0.005);
}

TEST(NonlinearForces, KalkerForcesFollow3_3_19To3_3_21) {
  const CreepCoefficients f{1000, 2, 0.01, 1200};
  const ContactForces F = kalkerForces({0.001, -0.002, 0.5}, f);
  EXPECT_DOUBLE_EQ(F.lateral, -1000 * -0.002 - 2 * 0.5);
  EXPECT_DOUBLE_EQ(F.longitudinal, 1200 * 0.001);
  EXPECT_DOUBLE_EQ(F.spin_moment, 2 * -0.002 - 0.01 * 0.5);
}

TEST(NonlinearForces, SaturationIsTheHeuristicCurveAndSmoothAtThree) {
  // F / (mu N) = r - r^2/3 + r^3/27 below 3, 1 above: value and slope continuous at r = 3.
  for (double r : {0.0, 0.5, 1.0, 2.0, 2.999})
    EXPECT_NEAR(r * saturationFactor(r), r - r * r / 3 + r * r * r / 27, 1e-15);
  for (double r : {3.0, 4.0, 100.0}) EXPECT_NEAR(r * saturationFactor(r), 1.0, 1e-15);
  const double e = 1e-6;
  EXPECT_NEAR((3 + e) * saturationFactor(3 + e), (3 - e) * saturationFactor(3 - e), 1e-12);
  // Every component scaled alike: the resultant's direction and the spin moment's share kept.
  const SaturatedForces s = saturate({30, 40, 2}, 10);
  EXPECT_NEAR(s.ratio, 5, 1e-15);
  EXPECT_NEAR(std::hypot(s.forces.lateral, s.forces.longitudinal), 10, 1e-12);
  EXPECT_NEAR(s.forces.lateral / s.forces.longitudinal, 0.75, 1e-15);
  EXPECT_NEAR(s.forces.spin_moment, 2.0 / 5, 1e-15);
}

TEST(NonlinearForces, ListedSaturationJumpsAtThreeWhenSpinTurnsTheForce) {
  // CREEP's r >= 3 branch points the force along the creepage: with spin creep the linear force
  // is not along it, so the printed model jumps at r = 3; the corrected one does not.
  const CreepCoefficients f{1000, 50, 0.01, 1000};
  const Creepage g{0.01, 0.02, 0.4};
  const ContactForces F = kalkerForces(g, f);
  const double r3 = std::hypot(F.lateral, F.longitudinal) / 3;  // limit that puts r at 3
  const auto below = saturateAsListed(F, g, r3 * (1 + 1e-9));
  const auto above = saturateAsListed(F, g, r3 * (1 - 1e-9));
  EXPECT_GT(std::abs(below.forces.lateral - above.forces.lateral), 0.01 * r3);
  const auto cBelow = saturate(F, r3 * (1 + 1e-9)), cAbove = saturate(F, r3 * (1 - 1e-9));
  EXPECT_NEAR(cBelow.forces.lateral, cAbove.forces.lateral, 1e-6 * r3);
}

TEST(NonlinearForces, LateralPositionsAreLookupsXPlusMinusL1SinYaw) {
  const Parameters p = thesis();
  State q = State::Zero();
  q[kX] = 0.001;
  q[kYaw] = 0.01;
  const WheelsetPositions y = wheelsetPositions(p, q);
  EXPECT_DOUBLE_EQ(y.front, 0.001 + p.half_wheelbase * std::sin(0.01));
  EXPECT_DOUBLE_EQ(y.rear, 0.001 - p.half_wheelbase * std::sin(0.01));
}

TEST(ConicalGeometry, Reproduces3_2_1To3_2_8AndEndsAtTheFlangeClearance) {
  const Parameters p = thesis();
  const ConicalGeometry g(p, 0.003);
  const double y = 0.002;
  const GeometrySample s = g.at(y);
  ASSERT_EQ(s.status, GeometryStatus::Ok);
  const double lam = p.conicity;
  EXPECT_DOUBLE_EQ(s.contact.left.wheel_radius, p.wheel_radius + lam * y);
  EXPECT_DOUBLE_EQ(s.contact.right.wheel_radius, p.wheel_radius - lam * y);
  EXPECT_NEAR(s.contact.left.roller_radius,
              p.roller_radius + p.rail_crown_radius * lam * lam / p.half_gauge * y, 1e-15);
  EXPECT_NEAR(s.contact.roll_angle, lam * y / p.half_gauge, 1e-15);
  EXPECT_NEAR(s.contact.left.contact_angle, std::atan(lam), 1e-15);
  EXPECT_EQ(g.at(0.003).status, GeometryStatus::Ok);
  EXPECT_EQ(g.at(0.0030001).status, GeometryStatus::OutOfRange);
  EXPECT_EQ(g.at(std::nan("")).status, GeometryStatus::OutOfRange);
  EXPECT_THROW(ConicalGeometry(p, 0.0), InputError);
  EXPECT_THROW(ConicalGeometry(p, std::nan("")), InputError);
}

TEST(NonlinearForces, ContactTrigIsTheTrigonometryOfTheGroundContactAngles) {
  // contactTrig forms sin and cos of delta_i +- phi by the addition theorems: against sin and cos
  // of groundContactAngles itself, flange-contact angles and a large roll included.
  TruckContact c;
  c.wheels = {WheelContact{0.09, 0.16, 0.05}, WheelContact{0.09, 0.16, 1.1},
              WheelContact{0.09, 0.16, -0.3}, WheelContact{0.09, 0.16, 0.7}};
  c.roll_front = 0.02;
  c.roll_rear = -0.35;
  const ContactTrig t = contactTrig(c);
  const auto g = groundContactAngles(c);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(t.sin_ground[i], std::sin(g[i]), 1e-15) << i;
    EXPECT_NEAR(t.cos_ground[i], std::cos(g[i]), 1e-15) << i;
    EXPECT_NEAR(t.tan_ground[i], std::tan(g[i]), 1e-14) << i;
    EXPECT_EQ(t.sin_contact[i], std::sin(c.wheels[i].contact_angle));
    EXPECT_EQ(t.cos_contact[i], std::cos(c.wheels[i].contact_angle));
  }
  EXPECT_EQ(t.sin_roll_rear, std::sin(-0.35));
}
