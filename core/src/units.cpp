#include "rrw/units.hpp"

namespace rrw {

double toSiFactor(Dimension d, UnitSystem system) {
  if (system == UnitSystem::SI) return 1.0;
  constexpr double ft = kMetresPerFoot;
  constexpr double lbf = kNewtonsPerPound;
  switch (d) {
    case Dimension::Dimensionless:
    case Dimension::Angle:
    case Dimension::AngularRate:
    case Dimension::Time: return 1.0;
    case Dimension::Length:
    case Dimension::Speed: return ft;
    case Dimension::Force: return lbf;
    case Dimension::Mass: return kKilogramsPerSlug;
    case Dimension::Inertia: return kKilogramsPerSlug * ft * ft;
    case Dimension::Moment:
    case Dimension::RotationalStiffness:
    case Dimension::RotationalDamping:
    case Dimension::ForceLength: return lbf * ft;
    case Dimension::ForceLength2: return lbf * ft * ft;
    case Dimension::Pressure: return kPascalsPerPsi;
  }
  return 1.0;
}

std::string_view unitLabel(Dimension d, UnitSystem system) {
  const bool si = system == UnitSystem::SI;
  switch (d) {
    case Dimension::Dimensionless: return "-";
    case Dimension::Length: return si ? "m" : "ft";
    case Dimension::Speed: return si ? "m/s" : "ft/s";
    case Dimension::Force: return si ? "N" : "lbf";
    case Dimension::Mass: return si ? "kg" : "slug";
    case Dimension::Inertia: return si ? "kg m^2" : "slug ft^2";
    case Dimension::Moment: return si ? "N m" : "lbf ft";
    case Dimension::RotationalStiffness: return si ? "N m/rad" : "lbf ft/rad";
    case Dimension::RotationalDamping: return si ? "N m s/rad" : "lbf ft s/rad";
    case Dimension::ForceLength: return si ? "N m" : "lbf ft";
    case Dimension::ForceLength2: return si ? "N m^2" : "lbf ft^2";
    case Dimension::Pressure: return si ? "Pa" : "psi";
    case Dimension::Angle: return "rad";
    case Dimension::AngularRate: return "rad/s";
    case Dimension::Time: return "s";
  }
  return "";
}

std::string_view unitSystemName(UnitSystem system) {
  return system == UnitSystem::SI ? "si" : "imperial";
}

bool parseUnitSystem(std::string_view text, UnitSystem& out) {
  if (text == "imperial") {
    out = UnitSystem::Imperial;
    return true;
  }
  if (text == "si") {
    out = UnitSystem::SI;
    return true;
  }
  return false;
}

}  // namespace rrw
