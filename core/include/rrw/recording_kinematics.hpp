// From the rig's four displacement transducers to the model's x_T, theta_T, theta_w, and back.
//
// The rig (thesis 2.3) measured, with Electro-Mike transducers, the lateral displacement of two
// points on one sideframe equally spaced about the truck centre, and the longitudinal
// displacement of each sideframe. The model (3.4.5-3.4.10) fixes what those points do:
//
//  * Axes: x lateral, s longitudinal (forward, +s = the leading wheelset's side), yaw about the
//    vertical. A small rotation psi moves a point at (s, x) by ds = -psi x, dx = +psi s; that is
//    the sign of 3.2.1-3.2.8, where the leading wheelset's lateral position is x_T + l1 theta_T.
//    "Left" below is the sideframe on the +x side. These are the 3D view's axes too
//    (truck_kinematics.hpp: its y is this x, its sideframe 0 this left one), and its body poses
//    give the same sensor readings (tests/core/test_recording_raw.cpp).
//  * The sideframes carry the wheelsets' ends (their lateral positions are x_T +- l1 theta_T) and
//    yaw with theta_T alone: I_f appears with theta_T'' only in 3.4.6.
//  * The wheelsets and the bolster yaw by theta_T + theta_w (the lateral creepages 3.3.5-3.3.6
//    see theta_w + theta_T), and the sideframe centres at x = +-d move longitudinally by
//    -+ d (theta_T + theta_w): the kinetic energy of 3.4.6-3.4.7 holds
//    (2 I_w + 2 M_f d^2 + I_b)(theta_T' + theta_w')^2 / 2, the 2 M_f d^2 being both sideframes
//    translating by d (theta_T + theta_w). Warp alone is the lozenge of a three-piece truck: the
//    sideframes stay parallel and slide against each other by 2 d theta_w.
//
// So, with lateral sensors at s = +-b/2 on a sideframe (y_f front, y_r rear) and the
// longitudinal displacements u_L (x = +d) and u_R (x = -d) of the sideframes (anywhere along
// them: a point on a sideframe moves longitudinally with its centre to first order):
//
//     y_f = x_T + (b/2) theta_T,    y_r = x_T - (b/2) theta_T,
//     u_L = -d (theta_T + theta_w), u_R = +d (theta_T + theta_w),
//
// and inverted (small angles, as the linear model):
//
//     x_T     = (y_f + y_r) / 2
//     theta_T = (y_f - y_r) / b                       the yaw: the sideframes' own rotation
//     theta_w = (u_R - u_L) / (2 d) - theta_T          the warp: wheelset/bolster yaw relative
//                                                      to the sideframes
//
// The longitudinal pair alone gives the wheelsets' yaw theta_T + theta_w; the lateral pair alone
// gives the sideframes' yaw theta_T; the warp is their difference. A sensor mounted the other
// way round is a sign of -1 in the import profile.
#pragma once

namespace rrw {

// Displacements of the four measured points, m, positive along +x (lateral) or +s (longitudinal).
struct SensorDisplacements {
  double lateral_front = 0;  // y_f, at s = +b/2
  double lateral_rear = 0;  // y_r, at s = -b/2
  double longitudinal_left = 0;  // u_L, sideframe at x = +d
  double longitudinal_right = 0;  // u_R, sideframe at x = -d
};

struct SensorLayout {
  double lateral_spacing = 0;  // b, m: distance between the two lateral sensors' points
  double sideframe_separation = 0;  // 2 d, m: distance between the sideframes
};

struct TruckDisplacement {
  double x = 0;  // x_T, m
  double yaw = 0;  // theta_T, rad
  double warp = 0;  // theta_w, rad
};

// The inversion above. Needs both lengths > 0 (checked where a layout is read, not here).
inline TruckDisplacement truckFromSensors(const SensorDisplacements& s, const SensorLayout& g) {
  TruckDisplacement t;
  t.x = 0.5 * (s.lateral_front + s.lateral_rear);
  t.yaw = (s.lateral_front - s.lateral_rear) / g.lateral_spacing;
  t.warp = (s.longitudinal_right - s.longitudinal_left) / g.sideframe_separation - t.yaw;
  return t;
}

// The forward relations above (for synthetic recordings and for checking the inversion).
inline SensorDisplacements sensorsFromTruck(const TruckDisplacement& t, const SensorLayout& g) {
  const double halfB = 0.5 * g.lateral_spacing, d = 0.5 * g.sideframe_separation;
  SensorDisplacements s;
  s.lateral_front = t.x + halfB * t.yaw;
  s.lateral_rear = t.x - halfB * t.yaw;
  s.longitudinal_left = -d * (t.yaw + t.warp);
  s.longitudinal_right = d * (t.yaw + t.warp);
  return s;
}

}  // namespace rrw
