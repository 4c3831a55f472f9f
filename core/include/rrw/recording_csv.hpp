// Writes a recording in the processed format the readers take back: '#' comment lines, then the
// header "t [s],x [ft],yaw [rad],warp [rad]" (units named, so nothing is left to guess), then one
// row per sample. Missing channels are left out of the header and the rows.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "rrw/recording_data.hpp"
#include "rrw/units.hpp"

namespace rrw {

void writeProcessedCsv(std::ostream& out, const Recording& r, UnitSystem units,
                       const std::vector<std::string>& comments = {});

}  // namespace rrw
