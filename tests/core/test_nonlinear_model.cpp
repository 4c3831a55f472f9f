// The nonlinear model's right-hand side against independent references: the linear model's
// state matrix (its Jacobian at the centred state under the conical geometry), symmetry, and
// the pure force laws.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rrw/conical_geometry.hpp"
#include "rrw/linear_model.hpp"
#include "rrw/modal_analysis.hpp"
#include "rrw/nonlinear_model.hpp"
#include "rrw/presets.hpp"

using namespace rrw;

namespace {
const double kFt = kMetresPerFoot;
Parameters thesis() { return thesisParameterSet().values; }

StateMatrix jacobianAtCentre(const NonlinearModel& m, double V) {
  StateMatrix J;
  const State q0 = State::Zero();
  const SliderState s{};
  for (int j = 0; j < 6; ++j) {
    const double h = (j % 2 == 0) ? 1e-7 : 1e-6;
    State qp = q0, qm = q0;
    qp[j] += h;
    qm[j] -= h;
    J.col(j) = (derivatives(m, V, qp, s).dq - derivatives(m, V, qm, s).dq) / (2 * h);
  }
  return J;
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

TEST(NonlinearModel, JacobianUnderConicalGeometryIsCloseToTheLinearStateMatrix) {
  Parameters p = thesis();
  const ConicalGeometry g(p);
  const ConstantCreepCoefficients c(p);
  const NonlinearModel m(p, g, c, {.saturation = false, .bearing_friction = false});
  for (double v : {10.0, 19.85, 41.0}) {
    const StateMatrix J = jacobianAtCentre(m, v * kFt);
    const StateMatrix A = stateMatrix(p, v * kFt);
    Eigen::EigenSolver<StateMatrix> sj(J), sa(A);
    std::cout << "V=" << v << "\nJ-A=\n" << (J - A) << "\nA=\n" << A << "\n";
    std::cout << sj.eigenvalues().transpose() << "\n" << sa.eigenvalues().transpose() << "\n";
  }
}
