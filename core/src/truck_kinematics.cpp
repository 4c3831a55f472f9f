#include "rrw/truck_kinematics.hpp"

#include <cmath>
#include <numbers>

// Which body moves how for (x_T, theta_T, theta_w), read off the inertia terms of the equations
// of motion 3.4.5-3.4.7 (thesis 3.4). posesAt() uses finite angles, reducing to that mapping to
// first order; truckVelocities() is the first-order map whose kinetic energy is 1/2 q'^T M q'
// (tests/core/test_truck_kinematics.cpp checks it).
// Derivation: docs/kinematics.md#body-poses

namespace rrw {
namespace {

struct Coordinates {
  double x, yaw, warp;
};

Coordinates coordinates(const State& q, double scale) {
  return {scale * q[kX], scale * q[kYaw], scale * q[kWarp]};
}

// A point given in the truck frame, in the rig frame.
BodyPose inTruckFrame(const Coordinates& c, double s, double n, double z, double relativeYaw) {
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  return {s * cy - n * sy, c.x + s * sy + n * cy, z, c.yaw + relativeYaw};
}

TruckPoses posesAt(const Parameters& p, const Coordinates& c) {
  const double l1 = p.half_wheelbase, d = p.half_sideframe_separation;
  const double z = axleHeight(p);
  TruckPoses out;
  out.wheelsets[0] = inTruckFrame(c, l1, 0, z, c.warp);
  out.wheelsets[1] = inTruckFrame(c, -l1, 0, z, c.warp);
  for (int i = 0; i < 2; ++i) {
    const double e = i == 0 ? 1.0 : -1.0;
    out.sideframes[static_cast<std::size_t>(i)] =
        inTruckFrame(c, -e * d * std::sin(c.warp), e * d * std::cos(c.warp), z, 0.0);
  }
  out.bolster = inTruckFrame(c, 0, 0, z, c.warp);

  const double L = kRestrainingBarLength;
  const double pinX = -L;
  const double dx = out.bolster.x - pinX, dy = out.bolster.y;
  out.restraining_bar.pose = {pinX + dx / 2, dy / 2, z, std::atan2(dy, dx)};
  out.restraining_bar.length = std::hypot(dx, dy);
  return out;
}

double wrapAngle(double a) {
  const double turn = 2 * std::numbers::pi;
  const double w = std::fmod(a, turn);
  return w < 0 ? w + turn : w;
}

}  // namespace

double axleHeight(const Parameters& p) { return p.roller_radius + p.wheel_radius; }

std::array<double, 2> rollerShaftPositions(const Parameters& p) {
  return {p.half_wheelbase, -p.half_wheelbase};
}

TruckPoses truckPoses(const Parameters& p, const State& q) {
  return posesAt(p, coordinates(q, 1.0));
}

TruckPoses exaggeratedTruckPoses(const Parameters& p, const State& q, double exaggeration) {
  return posesAt(p, coordinates(q, exaggeration));
}

TruckVelocities truckVelocities(const Parameters& p, const State& q) {
  const double l1 = p.half_wheelbase, d = p.half_sideframe_separation;
  const double xd = q[kXDot], td = q[kYawDot], wd = q[kWarpDot];
  TruckVelocities v;
  v.wheelsets[0] = {0, xd + l1 * td, td + wd};
  v.wheelsets[1] = {0, xd - l1 * td, td + wd};
  v.sideframes[0] = {-d * (td + wd), xd, td};
  v.sideframes[1] = {d * (td + wd), xd, td};
  v.bolster = {0, xd, td + wd};
  v.restraining_bar = {0, xd / 2, xd / kRestrainingBarLength};
  return v;
}

double wheelSpinAngle(const Parameters& p, double speed, double t) {
  return wrapAngle(speed * t / p.wheel_radius);
}

double rollerSpinAngle(const Parameters& p, double speed, double t) {
  return wrapAngle(-speed * t / p.roller_radius);
}

}  // namespace rrw
