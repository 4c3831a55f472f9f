// Unit systems and the dimensions of the model's quantities.
//
// Core works in SI throughout. The thesis works in the US customary engineering system
// (ft, lbf, slug, s, rad); conversion happens only at the edges: files, the CLI and the UI.
#pragma once

#include <string>
#include <string_view>

namespace rrw {

enum class UnitSystem { Imperial, SI };

// Physical dimension of a quantity, named by what it is in this model.
enum class Dimension {
  Dimensionless,
  Length,  // ft | m
  Speed,  // ft/s | m/s
  Force,  // lbf | N
  Mass,  // slug | kg
  Inertia,  // slug ft^2 | kg m^2
  Moment,  // lbf ft | N m
  RotationalStiffness,  // lbf ft/rad | N m/rad
  RotationalDamping,  // lbf ft s/rad | N m s/rad
  ForceLength,  // lbf ft | N m   (the creep coefficient f12)
  ForceLength2,  // lbf ft^2 | N m^2 (the creep coefficient f22)
  Pressure,  // psi | Pa
  Angle,  // rad | rad
  AngularRate,  // rad/s | rad/s
  Time,  // s | s
};

// Exact definitions (NIST SP 811): 1 ft = 0.3048 m, 1 lbf = 4.4482216152605 N.
inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kNewtonsPerPound = 4.4482216152605;
// 1 slug = 1 lbf s^2 / ft.
inline constexpr double kKilogramsPerSlug = kNewtonsPerPound / kMetresPerFoot;
inline constexpr double kPascalsPerPsi = kNewtonsPerPound / (0.0254 * 0.0254);

// Factor f such that value_SI = f * value_in(system).
double toSiFactor(Dimension d, UnitSystem system);

inline double toSi(double value, Dimension d, UnitSystem system) {
  return value * toSiFactor(d, system);
}
inline double fromSi(double value, Dimension d, UnitSystem system) {
  return value / toSiFactor(d, system);
}

// Unit label, e.g. "lbf ft/rad" or "N m/rad".
std::string_view unitLabel(Dimension d, UnitSystem system);

std::string_view unitSystemName(UnitSystem system);  // "imperial" | "si"
// Parses "imperial" or "si" (case-sensitive, as written in files); false when neither.
bool parseUnitSystem(std::string_view text, UnitSystem& out);

}  // namespace rrw
