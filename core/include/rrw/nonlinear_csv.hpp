// CSV writers for the nonlinear model's results, in a chosen unit system.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "rrw/hunting_analysis.hpp"
#include "rrw/nonlinear_simulation.hpp"
#include "rrw/units.hpp"

namespace rrw {

// timeHistoryCsvHeader ("t [s],x [ft],..."), then, for samples with diagnostics, per wheel
// i = 1..4: delta_i [rad], r_i, R_i (lengths), gamma_lo_i, gamma_la_i, gamma_sp_i (1/length),
// F_la_i, F_lo_i (forces), M_sp_i (moment), sat_i (force ratio r), flange_i (0/1); then M_bear
// (moment). Every dimensioned column names its unit, as "r_1 [ft]".
void writeNonlinearHistoryCsv(std::ostream& out, const std::vector<NonlinearSample>& h,
                              UnitSystem units, bool diagnostics);

// The same header and rows one at a time, for writing while the run computes: the header with its
// line end; a row (with its line end) appended to `out`.
std::string nonlinearHistoryCsvHeader(UnitSystem units, bool diagnostics);
void appendNonlinearHistoryRow(std::string& out, const NonlinearSample& s, UnitSystem units,
                               bool diagnostics);

// "sweep,speed [ft/s],amplitude [ft],frequency [rad/s],class": sweep is "up" or "down".
void writeBifurcationCsv(std::ostream& out, const BifurcationDiagram& d, UnitSystem units);

}  // namespace rrw
