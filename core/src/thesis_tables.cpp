#include "rrw/thesis_tables.hpp"

#include <array>

#include "rrw/presets.hpp"
#include "rrw/units.hpp"

namespace rrw::thesis {
namespace {

constexpr std::array<DampingRow, 22> kTable2{{
    {14.18, 227.6, 350.0, 0.17, 8.3},  {17.02, 227.6, 350.0, 0.13, 10.2},
    {19.85, 227.6, 350.0, 0.12, 12.0}, {22.69, 227.6, 350.0, 0.09, 14.0},
    {14.18, 455.2, 350.0, 0.21, 8.0},  {17.02, 455.2, 350.0, 0.19, 9.5},
    {19.85, 455.2, 350.0, 0.16, 10.9}, {22.69, 455.2, 350.0, 0.14, 13.2},
    {25.53, 455.2, 350.0, 0.12, 14.9}, {17.02, 682.8, 350.0, 0.26, 8.8},
    {19.85, 682.8, 350.0, 0.20, 11.3}, {22.69, 682.8, 350.0, 0.18, 13.3},
    {28.36, 682.8, 350.0, 0.13, 14.6}, {8.51, 227.6, 0.0, 0.027, 5.5},
    {11.34, 227.6, 0.0, 0.018, 7.3},   {14.18, 227.6, 0.0, 0.017, 8.5},
    {11.34, 227.6, 263.8, 0.05, 6.6},  {14.18, 227.6, 263.8, 0.04, 8.3},
    {17.02, 227.6, 263.8, 0.03, 10.2}, {11.34, 455.2, 263.8, 0.07, 6.7},
    {17.02, 455.2, 263.8, 0.04, 9.4},  {22.69, 455.2, 263.8, 0.01, 13.1},
}};

constexpr std::array<DampingRow, 23> kTable6{{
    {14.18, 227.6, 350.0, 0.060, 8.15},  {17.02, 227.6, 350.0, 0.054, 9.78},
    {19.85, 227.6, 350.0, 0.047, 11.40}, {22.69, 227.6, 350.0, 0.040, 13.03},
    {14.18, 455.2, 350.0, 0.089, 8.13},  {17.02, 455.2, 350.0, 0.083, 9.76},
    {19.85, 455.2, 350.0, 0.077, 11.38}, {22.69, 455.2, 350.0, 0.070, 13.01},
    {25.53, 455.2, 350.0, 0.062, 14.64}, {41.00, 455.2, 350.0, 0.000, 23.26},
    {17.02, 682.8, 350.0, 0.113, 9.73},  {19.85, 682.8, 350.0, 0.107, 11.34},
    {22.69, 682.8, 350.0, 0.099, 12.97}, {28.36, 682.8, 350.0, 0.082, 16.21},
    {8.51, 227.6, 0.0, 0.020, 4.89},     {11.34, 227.6, 0.0, 0.017, 6.51},
    {14.18, 227.6, 0.0, 0.013, 8.14},    {11.34, 227.6, 263.8, 0.052, 6.51},
    {14.18, 227.6, 263.8, 0.048, 8.14},  {17.02, 227.6, 263.8, 0.042, 9.78},
    {11.34, 455.2, 263.8, 0.082, 6.50},  {17.02, 455.2, 263.8, 0.072, 9.76},
    {22.69, 455.2, 263.8, 0.058, 13.00},
}};

constexpr std::array<HuntingRow, 7> kTable8{{
    {0.0, 227.6, 21, 22, 18},
    {0.0, 455.2, 31, 32, 20},
    {263.8, 227.6, 32, 32, 23},
    {263.8, 455.2, 39, 40, 24},
    {350.0, 227.6, 34, 35, 33},
    {350.0, 455.2, 41, 42, 36},
    {350.0, 682.8, 47, 47, 41},
}};

}  // namespace

std::span<const DampingRow> table2Experiment() { return kTable2; }
std::span<const DampingRow> table6Linmod() { return kTable6; }
std::span<const HuntingRow> table8Hunting() { return kTable8; }

Parameters setupParameters(const Parameters& base, double yaw_stiffness_lbft,
                           double warp_stiffness_lbft) {
  Parameters p = base;
  p.yaw_stiffness = toSi(yaw_stiffness_lbft, Dimension::RotationalStiffness, UnitSystem::Imperial);
  p.warp_stiffness =
      toSi(warp_stiffness_lbft, Dimension::RotationalStiffness, UnitSystem::Imperial);
  return p;
}

Parameters setupParameters(double yaw_stiffness_lbft, double warp_stiffness_lbft) {
  return setupParameters(thesisParameterSet().values, yaw_stiffness_lbft, warp_stiffness_lbft);
}

}  // namespace rrw::thesis
