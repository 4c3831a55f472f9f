// A simulated run's times and one state column as plain vectors: the form core's recording
// alignment (residual, cross-correlation) takes next to a recording's columns.
#pragma once

#include <vector>

#include "rrw/state.hpp"

namespace rrw::ui {

inline std::vector<double> historyColumn(const TimeHistory& h, StateIndex k) {
  std::vector<double> v(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) v[i] = h[i].q[k];
  return v;
}

inline std::vector<double> historyTimes(const TimeHistory& h) {
  std::vector<double> v(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) v[i] = h[i].t;
  return v;
}

}  // namespace rrw::ui
