#include "model/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rrw::ui {

QColor runColour(int index) {
  // Tableau 10, without its grey (reserved for grids) and its red (reserved for "critical").
  static constexpr std::array<QRgb, 8> kColours{0x1f77b4, 0xff7f0e, 0x2ca02c, 0x9467bd,
                                                0x8c564b, 0xe377c2, 0xbcbd22, 0x17becf};
  const auto i = static_cast<std::size_t>(std::abs(index)) % kColours.size();
  return QColor::fromRgb(kColours[i]);
}

QColor huntingColour() { return QColor(0xc2, 0x18, 0x5b); }
QColor criticalColour() { return QColor(0xd6, 0x27, 0x28); }
QColor table2Colour() { return QColor(0xe6, 0x55, 0x0d); }
QColor table6Colour() { return QColor(0x2c, 0xa0, 0x2c); }

QColor speedColour(double fraction) {
  // Viridis at five stops, linearly interpolated: perceptually ordered and colour-blind safe.
  static constexpr std::array<std::array<double, 3>, 5> kStops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  const double f = std::clamp(fraction, 0.0, 1.0) * 4.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(f), 3);
  const double w = f - static_cast<double>(i);
  auto mix = [&](std::size_t c) {
    return static_cast<int>(std::lround(kStops[i][c] * (1 - w) + kStops[i + 1][c] * w));
  };
  return QColor(mix(0), mix(1), mix(2));
}

}  // namespace rrw::ui
