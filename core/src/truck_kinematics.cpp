#include "rrw/truck_kinematics.hpp"

#include <cmath>
#include <numbers>

// Which body moves how, read off the inertia terms of 3.4.5-3.4.7.
//
// The kinetic energy of the model is T = 1/2 q'^T M q' with q = (x_T, theta_T, theta_w) and
//   M_xx = 2 M_w + M_b + M_rr/3 + 2 M_f                      (3.4.5)
//   M_TT = 2 I_w + 2 I_f + 2 M_w l1^2 + 2 M_f d^2 + I_b      (3.4.6, theta_T'')
//   M_Tw = M_wT = M_ww = 2 I_w + 2 M_f d^2 + I_b             (3.4.6 theta_w'', 3.4.7)
// and no x-yaw coupling. Term by term:
//
// Lateral, x_T: every body translates sideways with x_T (M_xx holds every mass), except that the
//   restraining bar contributes M_rr/3: a uniform bar pinned to the stand at its far end whose
//   near end follows the bolster, 1/2 (M_rr L^2/3) (x_T'/L)^2 = 1/2 (M_rr/3) x_T'^2.
//
// Truck yaw, theta_T: the whole truck turns as one rigid body about its centre.
//   2 M_w l1^2: the wheelset centres, at x = +-l1, translate laterally by +-l1 theta_T.
//   2 M_f d^2:  the sideframe centres, at y = +-d, translate longitudinally by -+d theta_T.
//   2 I_w, 2 I_f, I_b: wheelsets, sideframes and bolster all yaw by theta_T.
//   No bar term: the bar is attached at the truck centre, which yaw does not move.
//
// Warp, theta_w: the truck shears as a parallelogram (sideframes pinned to the axle ends).
//   2 I_w: the wheelsets yaw by theta_w about their own centres (no M_w l1^2: they do not
//          translate, so a warped wheelset stays centred on its roller).
//   2 M_f d^2 with no I_f: the sideframes do not yaw in warp; they slide longitudinally, the
//          +y one by -d theta_w and the -y one by +d theta_w, following the axle ends.
//   I_b: the bolster yaws with the wheelsets; the yaw spring K_theta, which acts on theta_T +
//          theta_w in 3.4.6-3.4.7, is the bolster's restraint against the stand.
//
// The cross terms M_Tw = M_ww follow exactly when the yaw angles add: a wheelset and the bolster
// yaw by theta_T + theta_w, a sideframe by theta_T alone, and a sideframe's longitudinal motion is
// -+d (theta_T + theta_w). Summed over the bodies,
//   T = 1/2 M_xx x_T'^2 + 1/2 (2 I_f + 2 M_w l1^2) theta_T'^2
//       + 1/2 (2 I_w + 2 M_f d^2 + I_b) (theta_T' + theta_w')^2,
// which is 1/2 q'^T M q' with the M above (tests/core/test_truck_kinematics.cpp checks it).
//
// Finite-angle form, used for display (it reduces to the above to first order): a truck frame at
// (0, x_T) yawed by theta_T carries the wheelset centres at (+-l1, 0) and the bolster at its
// origin; a wheelset yawed by theta_w in that frame carries its bearing at lateral offset e d
// (e = +-1) to (s - e d sin theta_w, e d cos theta_w), the same offset at both axles, so each
// sideframe stays parallel to the truck frame with its centre at (-e d sin theta_w, e d cos
// theta_w), which is also where the yawed bolster's end lies.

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
