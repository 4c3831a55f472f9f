// CSV writers for results (time histories, root loci), in a chosen unit system.
#pragma once

#include <ostream>
#include <vector>

#include "rrw/modal_analysis.hpp"
#include "rrw/state.hpp"
#include "rrw/units.hpp"

namespace rrw {

// Header "t,x,xdot,yaw,yawdot,warp,warpdot", then one row per sample; lengths in ft or m.
void writeTimeHistoryCsv(std::ostream& out, const TimeHistory& h, UnitSystem units);

// Header "speed,mode,re,im,zeta,wn", one row per mode per speed; speed in ft/s or m/s.
void writeRootLocusCsv(std::ostream& out, const std::vector<ModalAnalysis>& locus,
                       UnitSystem units);

}  // namespace rrw
