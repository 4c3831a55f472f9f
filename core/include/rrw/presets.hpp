// Built-in parameter sets: the thesis's truck (vt-1989) and the seven yaw/warp stiffness setups
// of its Tables 4 and 8.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "rrw/parameters.hpp"

namespace rrw {

struct PresetInfo {
  std::string_view name;
  std::string_view description;
  double yaw_stiffness_lbft;  // the setup's K_theta, lbf ft/rad
  double warp_stiffness_lbft;  // the setup's K_w, lbf ft/rad
};

inline constexpr std::string_view kDefaultPreset = "vt-1989";

std::span<const PresetInfo> presets();
// The named preset, or nothing if there is no such preset.
std::optional<ParameterSet> findPreset(std::string_view name);
// The thesis parameter set (vt-1989), for code that needs it without a lookup.
ParameterSet thesisParameterSet();
// The name of the preset matching a (K_theta, K_w) setup in lbf ft/rad, or empty.
std::string_view setupPresetName(double yaw_lbft, double warp_lbft);

}  // namespace rrw
