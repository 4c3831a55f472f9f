#include "rrw/nonlinear_setup.hpp"

namespace rrw {

std::string_view geometryKindName(GeometryKind k) {
  switch (k) {
    case GeometryKind::Conical: return "conical";
  }
  return "unknown";
}

std::unique_ptr<WheelRailGeometry> makeGeometry(const Parameters& p, const GeometryChoice& g,
                                                bool /*listing_mode: no listing choices in a cone*/) {
  switch (g.kind) {
    case GeometryKind::Conical: return std::make_unique<ConicalGeometry>(p, g.flange_clearance);
  }
  throw InputError("unknown geometry kind");
}

std::unique_ptr<CreepCoefficientSource> makeCreepSource(const Parameters& p, bool) {
  return std::make_unique<ConstantCreepCoefficients>(p);
}

NonlinearSetup makeNonlinearSetup(const Parameters& p, const NonlinearOptions& o,
                                  const GeometryChoice& g) {
  NonlinearSetup s;
  s.geometry = makeGeometry(p, g, o.listing_mode);
  s.creep = makeCreepSource(p, o.listing_mode);
  s.model = std::make_unique<NonlinearModel>(p, *s.geometry, *s.creep, o);
  return s;
}

}  // namespace rrw
