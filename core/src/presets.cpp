#include "rrw/presets.hpp"

#include <array>
#include <cmath>

namespace rrw {
namespace {

constexpr std::string_view kThesisNotes =
    "Values of Table 5 and of the DATA statements in the LINMOD and NLINMOD listings "
    "(Appendices A and B). Table 5 prints both the sideframe mass and the restraining-bar mass "
    "as 'M_r'; the listings' DATA statements (MSUBF = 0.458 slug for one sideframe, MSUBRR = "
    "0.103 slug for the restraining bar) are authoritative and used here. The creep "
    "coefficients are the 100% Kalker values; creep_factor = 0.70 is the fraction the thesis "
    "applied (5.2). The break-away moment is half the measured 0.36 lbf ft per bearing (4.4). "
    "Young's modulus 30.0E6 psi and Poisson's ratio 0.25 are NLINMOD CREEP's (the OCR shows "
    "'30.06').";

// The seven stiffness setups of Tables 4 and 8 (K_theta, K_w in lbf ft/rad).
constexpr std::array<PresetInfo, 8> kPresets{{
    {"vt-1989", "Thesis truck, K_theta 350.0, K_w 455.2 lbf ft/rad (Figures 15, 21)", 350.0, 455.2},
    {"vt-1989-yaw0-warp227.6", "Table 4/8 setup: no yaw bar, one warp bar per side", 0.0, 227.6},
    {"vt-1989-yaw0-warp455.2", "Table 4/8 setup: no yaw bar, two warp bars per side", 0.0, 455.2},
    {"vt-1989-yaw263.8-warp227.6", "Table 4/8 setup: yaw pins at 3.45 in, one warp bar", 263.8,
     227.6},
    {"vt-1989-yaw263.8-warp455.2", "Table 4/8 setup: yaw pins at 3.45 in, two warp bars", 263.8,
     455.2},
    {"vt-1989-yaw350-warp227.6", "Table 4/8 setup: yaw pins at 2.60 in, one warp bar", 350.0,
     227.6},
    {"vt-1989-yaw350-warp455.2", "Table 4/8 setup: yaw pins at 2.60 in, two warp bars", 350.0,
     455.2},
    {"vt-1989-yaw350-warp682.8", "Table 4/8 setup: yaw pins at 2.60 in, three warp bars", 350.0,
     682.8},
}};

Parameters thesisValues() {
  constexpr auto I = UnitSystem::Imperial;
  auto v = [](double x, Dimension d) { return toSi(x, d, I); };
  using D = Dimension;
  Parameters p;
  p.half_gauge = v(0.5, D::Length);
  p.half_sideframe_separation = v(0.3646, D::Length);
  p.half_wheelbase = v(0.5833, D::Length);
  p.wheel_radius = v(0.3, D::Length);
  p.roller_radius = v(0.5417, D::Length);
  p.rail_crown_radius = v(0.167, D::Length);
  p.conicity = 0.05;
  p.load_per_wheel = v(25.9, D::Force);
  p.wheelset_mass = v(0.958, D::Mass);
  p.bolster_mass = v(0.111, D::Mass);
  p.sideframe_mass = v(0.458, D::Mass);
  p.restraining_bar_mass = v(0.103, D::Mass);
  p.wheelset_yaw_inertia = v(0.228, D::Inertia);
  p.sideframe_yaw_inertia = v(0.122, D::Inertia);
  p.bolster_yaw_inertia = v(0.0096, D::Inertia);
  p.warp_stiffness = v(455.2, D::RotationalStiffness);
  p.yaw_stiffness = v(350.0, D::RotationalStiffness);
  p.warp_damping = 0.0;
  p.yaw_damping = 0.0;
  p.f11 = v(8656.3, D::Force);
  p.f12 = v(4.1406, D::ForceLength);
  p.f22 = v(0.0033763, D::ForceLength2);
  p.f33 = v(9547.5, D::Force);
  p.creep_factor = 0.70;
  p.friction_coefficient = 0.65;
  p.youngs_modulus = v(30.0e6, D::Pressure);
  p.poisson_ratio = 0.25;
  p.bearing_breakaway_moment = v(0.18, D::Moment);
  p.bearing_stiffness_factor = 100.0;
  return p;
}

}  // namespace

std::span<const PresetInfo> presets() { return kPresets; }

std::optional<ParameterSet> findPreset(std::string_view name) {
  for (const auto& preset : kPresets) {
    if (preset.name != name) continue;
    ParameterSet set{std::string(preset.name),
                     std::string(preset.description) + ". " + std::string(kThesisNotes),
                     thesisValues()};
    set.values.yaw_stiffness =
        toSi(preset.yaw_stiffness_lbft, Dimension::RotationalStiffness, UnitSystem::Imperial);
    set.values.warp_stiffness =
        toSi(preset.warp_stiffness_lbft, Dimension::RotationalStiffness, UnitSystem::Imperial);
    return set;
  }
  return std::nullopt;
}

ParameterSet thesisParameterSet() { return *findPreset(kDefaultPreset); }

std::string_view setupPresetName(double yaw_lbft, double warp_lbft) {
  for (std::size_t i = 1; i < kPresets.size(); ++i)
    if (std::abs(kPresets[i].yaw_stiffness_lbft - yaw_lbft) < 1e-9 &&
        std::abs(kPresets[i].warp_stiffness_lbft - warp_lbft) < 1e-9)
      return kPresets[i].name;
  return {};
}

}  // namespace rrw
