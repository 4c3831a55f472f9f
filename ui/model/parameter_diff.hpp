// Differences between two parameter sets, for "Compare with...".
#pragma once

#include <vector>

#include "rrw/parameters.hpp"

namespace rrw::ui {

struct ParameterDifference {
  const ParameterInfo* info;
  double ours;  // SI
  double theirs;  // SI
};

// The parameters whose values differ by more than a relative 1e-12 (what an imperial/SI round trip
// through a file may leave), in table order.
std::vector<ParameterDifference> differences(const Parameters& ours, const Parameters& theirs);

}  // namespace rrw::ui
