// CSV writers for the nonlinear model's results, in a chosen unit system.
#pragma once

#include <ostream>
#include <vector>

#include "rrw/hunting_analysis.hpp"
#include "rrw/nonlinear_simulation.hpp"
#include "rrw/units.hpp"

namespace rrw {

// "t,x,xdot,yaw,yawdot,warp,warpdot", then, for samples with diagnostics, per wheel i = 1..4:
// delta_i, r_i, R_i (lengths), gamma_lo_i, gamma_la_i, gamma_sp_i (1/length), F_la_i, F_lo_i
// (forces), M_sp_i (moment), sat_i (force ratio r), flange_i (0/1); then M_bear (moment).
void writeNonlinearHistoryCsv(std::ostream& out, const std::vector<NonlinearSample>& h,
                              UnitSystem units, bool diagnostics);

// "sweep,speed,amplitude,frequency,class": sweep is "up" or "down".
void writeBifurcationCsv(std::ostream& out, const BifurcationDiagram& d, UnitSystem units);

}  // namespace rrw
