// Where each body of the truck is, given the model's three coordinates: the kinematics implied by
// the inertia terms of the equations of motion 3.4.5-3.4.7 (the same as in 3.4.8-3.4.10).
//
// Rig frame (SI): origin midway between the two roller shafts, at the height of the shaft axes;
// x along the rig towards wheelset 1 (the "forward" direction of travel), y lateral, positive
// towards wheels 1 and 3 (the side whose rolling radius grows with x_T, 3.2.1 and 3.2.3), z up.
// Yaw is about +z (counter-clockwise seen from above), so a body point at longitudinal offset s
// moves laterally by s * yaw, as the lateral creepages 3.3.13-3.3.14 assume (x_T' + l1 theta_T').
#pragma once

#include <array>

#include "rrw/parameters.hpp"
#include "rrw/state.hpp"

namespace rrw {

// A body's reference point in the rig frame and its yaw about the vertical.
struct BodyPose {
  double x = 0;  // longitudinal, m
  double y = 0;  // lateral, m
  double z = 0;  // vertical, m
  double yaw = 0;  // rad
};

// The restraining bar runs along the rig from a pin on the test stand, behind wheelset 2, to the
// bolster's centre; its pose is that of its midpoint, and it spans pin to bolster.
struct BarPose {
  BodyPose pose;
  double length = 0;  // pin-to-bolster distance, m
};

// Index 0 is the leading wheelset (x = +l1, wheels 1 and 2), index 1 the trailing one (wheels 3
// and 4); sideframe 0 is on the +y side, sideframe 1 on the -y side.
struct TruckPoses {
  std::array<BodyPose, 2> wheelsets;
  std::array<BodyPose, 2> sideframes;
  BodyPose bolster;
  BarPose restraining_bar;
};

// Distance from the restraining bar's stand pin to the bolster centre. The thesis gives no length
// for the bar itself; 4.4 measures its yaw-stiffness deflection 29 in (0.737 m) from the yaw
// stiffness bar, at the stand end, which is the length used here.
inline constexpr double kRestrainingBarLength = 0.7366;

// Height of the wheel axles above the roller axes: the wheels sit on the rollers.
double axleHeight(const Parameters& p);

// Longitudinal positions of the two roller shafts (under wheelsets 0 and 1).
std::array<double, 2> rollerShaftPositions(const Parameters& p);

// The poses for a state q (only x_T, theta_T and theta_w are read). Finite rotations are used so
// that an exaggerated state still shows rigid, connected bodies; to first order the mapping is
// exactly the one the mass matrix encodes (derivation: docs/kinematics.md#body-poses).
TruckPoses truckPoses(const Parameters& p, const State& q);

// The same poses with x_T, theta_T and theta_w multiplied by `exaggeration`: the motions are
// millimetres and milliradians, too small to see at the truck's scale.
TruckPoses exaggeratedTruckPoses(const Parameters& p, const State& q, double exaggeration);

// Velocities of the body reference points and yaw rates, to first order in q: the linear map
// q' -> body velocities whose kinetic energy is 1/2 q'^T M q'.
struct BodyVelocity {
  double vx = 0;
  double vy = 0;
  double yaw_rate = 0;
};
struct TruckVelocities {
  std::array<BodyVelocity, 2> wheelsets;
  std::array<BodyVelocity, 2> sideframes;
  BodyVelocity bolster;
  BodyVelocity restraining_bar;  // of its midpoint
};
TruckVelocities truckVelocities(const Parameters& p, const State& q);

// Rotation angles about +y, rad, wrapped to [0, 2 pi): a wheel rolls as if travelling forward at
// `speed` (its top moves towards +x); the roller surface under it moves backwards, so the roller
// turns the other way. Speed in m/s, time in s.
double wheelSpinAngle(const Parameters& p, double speed, double t);
double rollerSpinAngle(const Parameters& p, double speed, double t);

}  // namespace rrw
