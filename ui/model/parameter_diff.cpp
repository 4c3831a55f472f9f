#include "model/parameter_diff.hpp"

#include <algorithm>
#include <cmath>

namespace rrw::ui {

std::vector<ParameterDifference> differences(const Parameters& ours, const Parameters& theirs) {
  std::vector<ParameterDifference> out;
  for (const ParameterInfo& info : parameterTable()) {
    const double a = ours.*info.member;
    const double b = theirs.*info.member;
    if (std::abs(a - b) > 1e-12 * std::max(std::abs(a), std::abs(b))) out.push_back({&info, a, b});
  }
  return out;
}

}  // namespace rrw::ui
