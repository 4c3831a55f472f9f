// From the rig's four displacement transducers (thesis 2.3) to the model's x_T, theta_T, theta_w,
// and back, by the kinematics the equations of motion 3.4.5-3.4.10 imply, to first order in the
// angles. With lateral points y_f, y_r at s = +-b/2 on one sideframe and the longitudinal
// displacements u_L, u_R of the sideframes at x = +d, -d:
//
//     x_T = (y_f + y_r) / 2,   theta_T = (y_f - y_r) / b,   theta_w = (u_R - u_L) / (2 d) - theta_T
//
// Derivation, axes and signs: docs/kinematics.md#sensors-to-coordinates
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

// The forward relations, y_f, y_r = x_T +- (b/2) theta_T and u_L, u_R = -+d (theta_T + theta_w)
// (for synthetic recordings and for checking the inversion).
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
