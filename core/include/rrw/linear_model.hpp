// The linear 3-degree-of-freedom truck-on-rollers model (thesis 3.2-3.4; LINMOD's CALC).
//
// Coned wheels on crowned cylindrical rollers (3.2.1-3.2.8), linear creepages (3.3.11-3.3.18),
// Kalker's linear creep laws (3.3.19-3.3.21) with constant coefficients, and the equations of
// motion 3.4.8-3.4.10 written as  M q'' + C(V) q' + K q = 0  with q = (x_T, theta_T, theta_w).
#pragma once

#include <Eigen/Core>

#include "rrw/parameters.hpp"
#include "rrw/state.hpp"

namespace rrw {

struct StructuralMatrices {
  Eigen::Matrix3d mass;
  Eigen::Matrix3d damping;
  Eigen::Matrix3d stiffness;
};

using StateMatrix = Eigen::Matrix<double, 6, 6>;

// The creep coefficients actually applied: creep_factor times the 100% values.
struct CreepCoefficients {
  double f11, f12, f22, f33;
};
CreepCoefficients appliedCreepCoefficients(const Parameters& p);

// Throws InputError unless speed is finite and > 0 (the creep damping terms go as 1/V).
void requirePositiveSpeed(double speed);

// M, C, K of 3.4.8-3.4.10 at forward speed `speed` (m/s).
StructuralMatrices linearMatrices(const Parameters& p, double speed);

// The 6x6 matrix A of q' = A q (3.5.1 with B = 0), states ordered as in state.hpp.
StateMatrix stateMatrix(const StructuralMatrices& m);
StateMatrix stateMatrix(const Parameters& p, double speed);

}  // namespace rrw
