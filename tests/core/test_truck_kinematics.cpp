#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rrw/linear_model.hpp"
#include "rrw/presets.hpp"
#include "rrw/truck_kinematics.hpp"

namespace {

using rrw::BodyPose;
using rrw::BodyVelocity;
using rrw::Parameters;
using rrw::State;

const Parameters& params() {
  static const Parameters p = rrw::thesisParameterSet().values;
  return p;
}

double kinetic(double m, double yawInertia, const BodyVelocity& v) {
  return 0.5 * m * (v.vx * v.vx + v.vy * v.vy) + 0.5 * yawInertia * v.yaw_rate * v.yaw_rate;
}

// Kinetic energy summed over the bodies, with the masses and inertias of Table 5; the bar is a
// uniform slender rod (I about its midpoint M L^2 / 12).
double bodyKineticEnergy(const Parameters& p, const State& q) {
  const auto v = rrw::truckVelocities(p, q);
  const double L = rrw::kRestrainingBarLength;
  double T = 0;
  for (const auto& w : v.wheelsets) T += kinetic(p.wheelset_mass, p.wheelset_yaw_inertia, w);
  for (const auto& f : v.sideframes) T += kinetic(p.sideframe_mass, p.sideframe_yaw_inertia, f);
  T += kinetic(p.bolster_mass, p.bolster_yaw_inertia, v.bolster);
  T += kinetic(p.restraining_bar_mass, p.restraining_bar_mass * L * L / 12, v.restraining_bar);
  return T;
}

double modelKineticEnergy(const Parameters& p, const State& q) {
  const Eigen::Matrix3d M = rrw::linearMatrices(p, 6.0).mass;
  const Eigen::Vector3d qd(q[rrw::kXDot], q[rrw::kYawDot], q[rrw::kWarpDot]);
  return 0.5 * qd.dot(M * qd);
}

State rates(double xd, double yd, double wd) {
  State q = State::Zero();
  q[rrw::kXDot] = xd;
  q[rrw::kYawDot] = yd;
  q[rrw::kWarpDot] = wd;
  return q;
}

State displaced(double x, double yaw, double warp) {
  State q = State::Zero();
  q[rrw::kX] = x;
  q[rrw::kYaw] = yaw;
  q[rrw::kWarp] = warp;
  return q;
}

TEST(TruckKinematics, KineticEnergyOfTheBodiesIsTheModelsMassMatrix) {
  // Each generalised rate alone gives a diagonal entry of M; pairs give the couplings.
  const State cases[] = {rates(0.1, 0, 0),      rates(0, 0.3, 0),    rates(0, 0, 0.3),
                         rates(0, 0.2, 0.5),    rates(0, 0.4, -0.4), rates(0.05, -0.2, 0.7),
                         rates(-0.3, 1.1, -0.2)};
  for (const State& q : cases) {
    const double expected = modelKineticEnergy(params(), q);
    EXPECT_NEAR(bodyKineticEnergy(params(), q), expected, 1e-12 * (1 + expected))
        << "qdot = " << q.transpose();
  }
}

TEST(TruckKinematics, VelocitiesAreTheDerivativesOfThePoses) {
  // The pose map and the velocity map are written separately; a central difference of the
  // poses along a direction of q must give the velocities for the same direction of q'.
  const Parameters& p = params();
  const State base = displaced(0.004, 0.01, -0.02);
  const Eigen::Vector3d dir(0.7, -0.3, 0.5);
  const double h = 1e-7;
  auto along = [&](double s) {
    return rrw::truckPoses(p, displaced(base[rrw::kX] + s * dir[0], base[rrw::kYaw] + s * dir[1],
                                        base[rrw::kWarp] + s * dir[2]));
  };
  const auto plus = along(h), minus = along(-h);
  const auto v = rrw::truckVelocities(p, rates(dir[0], dir[1], dir[2]));
  auto check = [&](const BodyPose& a, const BodyPose& b, const BodyVelocity& w, const char* what) {
    // First order in the base displacement: tolerate its size times the rate.
    const double tol = 0.03 * (std::abs(w.vx) + std::abs(w.vy) + std::abs(w.yaw_rate)) + 1e-6;
    EXPECT_NEAR((a.x - b.x) / (2 * h), w.vx, tol) << what;
    EXPECT_NEAR((a.y - b.y) / (2 * h), w.vy, tol) << what;
    EXPECT_NEAR((a.yaw - b.yaw) / (2 * h), w.yaw_rate, tol) << what;
  };
  for (std::size_t i = 0; i < 2; ++i) {
    check(plus.wheelsets[i], minus.wheelsets[i], v.wheelsets[i], "wheelset");
    check(plus.sideframes[i], minus.sideframes[i], v.sideframes[i], "sideframe");
  }
  check(plus.bolster, minus.bolster, v.bolster, "bolster");
  check(plus.restraining_bar.pose, minus.restraining_bar.pose, v.restraining_bar, "bar");
}

TEST(TruckKinematics, CentredStateIsSymmetric) {
  const Parameters& p = params();
  const auto t = rrw::truckPoses(p, State::Zero());
  EXPECT_DOUBLE_EQ(t.wheelsets[0].x, p.half_wheelbase);
  EXPECT_DOUBLE_EQ(t.wheelsets[1].x, -p.half_wheelbase);
  EXPECT_DOUBLE_EQ(t.sideframes[0].y, p.half_sideframe_separation);
  EXPECT_DOUBLE_EQ(t.sideframes[1].y, -p.half_sideframe_separation);
  for (const BodyPose& b : {t.wheelsets[0], t.wheelsets[1], t.sideframes[0], t.sideframes[1],
                            t.bolster, t.restraining_bar.pose}) {
    EXPECT_DOUBLE_EQ(b.yaw, 0.0);
    EXPECT_DOUBLE_EQ(b.z, p.wheel_radius + p.roller_radius);
  }
  for (const BodyPose& b : {t.wheelsets[0], t.wheelsets[1], t.bolster, t.restraining_bar.pose})
    EXPECT_DOUBLE_EQ(b.y, 0.0);
  for (const BodyPose& b : {t.sideframes[0], t.sideframes[1], t.bolster}) EXPECT_DOUBLE_EQ(b.x, 0);
  EXPECT_DOUBLE_EQ(t.restraining_bar.length, rrw::kRestrainingBarLength);
  const auto shafts = rrw::rollerShaftPositions(p);
  EXPECT_DOUBLE_EQ(shafts[0], t.wheelsets[0].x);
  EXPECT_DOUBLE_EQ(shafts[1], t.wheelsets[1].x);
}

TEST(TruckKinematics, WarpShearsAParallelogramThatStaysConnected) {
  const Parameters& p = params();
  const double d = p.half_sideframe_separation, l1 = p.half_wheelbase;
  const double warp = 0.2;  // a large, exaggerated angle: the finite form must stay rigid
  const auto t = rrw::truckPoses(p, displaced(0, 0, warp));
  for (std::size_t i = 0; i < 2; ++i) {
    const BodyPose& w = t.wheelsets[i];
    EXPECT_DOUBLE_EQ(w.yaw, warp);
    EXPECT_DOUBLE_EQ(w.y, 0.0);  // a warped wheelset stays centred on its roller
    EXPECT_DOUBLE_EQ(t.sideframes[i].yaw, 0.0);
  }
  EXPECT_DOUBLE_EQ(t.bolster.yaw, warp);
  EXPECT_LT(t.sideframes[0].x, 0.0);  // the +y sideframe slides back, the -y one forward
  EXPECT_GT(t.sideframes[1].x, 0.0);
  // Each axle end (bearing at lateral offset +-d on the yawed axle) is the end of a sideframe,
  // which is l1 ahead of or behind the sideframe centre.
  for (std::size_t axle = 0; axle < 2; ++axle) {
    const BodyPose& w = t.wheelsets[axle];
    for (std::size_t side = 0; side < 2; ++side) {
      const double e = side == 0 ? 1.0 : -1.0;
      const double bx = w.x - e * d * std::sin(w.yaw), by = w.y + e * d * std::cos(w.yaw);
      const double s = axle == 0 ? l1 : -l1;
      EXPECT_NEAR(bx, t.sideframes[side].x + s, 1e-15);
      EXPECT_NEAR(by, t.sideframes[side].y, 1e-15);
    }
  }
}

TEST(TruckKinematics, TruckYawTurnsEverythingRigidlyAboutTheCentre) {
  const Parameters& p = params();
  const double yaw = 0.15, x = 0.01;
  const auto c = rrw::truckPoses(p, State::Zero());
  const auto t = rrw::truckPoses(p, displaced(x, yaw, 0));
  auto rotated = [&](const BodyPose& b) {
    return BodyPose{b.x * std::cos(yaw) - b.y * std::sin(yaw),
                    x + b.x * std::sin(yaw) + b.y * std::cos(yaw), b.z, b.yaw + yaw};
  };
  for (std::size_t i = 0; i < 2; ++i) {
    for (const auto& [moved, centred] :
         {std::pair{t.wheelsets[i], c.wheelsets[i]}, std::pair{t.sideframes[i], c.sideframes[i]}}) {
      const BodyPose r = rotated(centred);
      EXPECT_NEAR(moved.x, r.x, 1e-15);
      EXPECT_NEAR(moved.y, r.y, 1e-15);
      EXPECT_NEAR(moved.yaw, r.yaw, 1e-15);
    }
  }
  EXPECT_NEAR(t.bolster.y, x, 1e-15);
  // The bar still reaches from its stand pin to the bolster centre.
  const auto& bar = t.restraining_bar;
  const double endX = bar.pose.x + bar.length / 2 * std::cos(bar.pose.yaw);
  const double endY = bar.pose.y + bar.length / 2 * std::sin(bar.pose.yaw);
  EXPECT_NEAR(endX, t.bolster.x, 1e-15);
  EXPECT_NEAR(endY, t.bolster.y, 1e-15);
  EXPECT_NEAR(bar.pose.x - bar.length / 2 * std::cos(bar.pose.yaw), -rrw::kRestrainingBarLength,
              1e-15);
}

TEST(TruckKinematics, ExaggerationScalesTheCoordinates) {
  const Parameters& p = params();
  const State q = displaced(0.003, 0.002, -0.004);
  const auto big = rrw::exaggeratedTruckPoses(p, q, 25.0);
  const auto ref = rrw::truckPoses(p, 25.0 * q);
  EXPECT_DOUBLE_EQ(big.wheelsets[0].y, ref.wheelsets[0].y);
  EXPECT_DOUBLE_EQ(big.sideframes[1].x, ref.sideframes[1].x);
  EXPECT_DOUBLE_EQ(big.bolster.yaw, ref.bolster.yaw);
}

TEST(TruckKinematics, WheelAndRollerSurfacesMoveTogether) {
  const Parameters& p = params();
  const double V = 6.05, t = 0.0123;  // small t: no wrap
  const double wheel = rrw::wheelSpinAngle(p, V, t);
  const double roller = rrw::rollerSpinAngle(p, V, t);
  EXPECT_NEAR(wheel * p.wheel_radius, V * t, 1e-12);
  // The roller turns the other way: its angle wraps to 2 pi minus the travelled arc.
  EXPECT_NEAR((2 * std::numbers::pi - roller) * p.roller_radius, V * t, 1e-12);
  for (double time : {0.0, 1.0, 100.0, 3600.0}) {
    EXPECT_GE(rrw::wheelSpinAngle(p, V, time), 0.0);
    EXPECT_LT(rrw::wheelSpinAngle(p, V, time), 2 * std::numbers::pi);
    EXPECT_GE(rrw::rollerSpinAngle(p, V, time), 0.0);
    EXPECT_LT(rrw::rollerSpinAngle(p, V, time), 2 * std::numbers::pi);
  }
}

}  // namespace
