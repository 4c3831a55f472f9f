#include "cli_nonlinear.hpp"

#include <cmath>
#include <sstream>

namespace rrw::cli {

NonlinearOptions NonlinearCliOptions::modelOptions() const {
  return {.saturation = !no_saturation,
          .bearing_friction = !no_bearing_friction,
          .listing_mode = listing_mode};
}

GeometryChoice NonlinearCliOptions::geometry(const CommonOptions& c) const {
  GeometryChoice g;
  g.kind = geometry_kind == "table" ? GeometryKind::ContactTable : GeometryKind::Conical;
  g.creep = creep_kind == "hertz-kalker"         ? CreepKind::HertzKalker
            : creep_kind == "hertz-kalker-exact" ? CreepKind::HertzKalkerExact
                                                 : CreepKind::Constant;
  if (flange_clearance != 0) {
    if (!std::isfinite(flange_clearance) || flange_clearance < 0)
      throw InputError("--flange-clearance: must be a finite length > 0");
    g.flange_clearance = c.lengthToSi(flange_clearance);
  }
  return g;
}

IntegratorKind NonlinearCliOptions::integratorKind() const {
  // NLINMOD's frozen forces belong to its fixed-step RK4.
  return listing_mode || integrator == "rk4" ? IntegratorKind::Rk4 : IntegratorKind::DormandPrince;
}

HuntingSettings NonlinearCliOptions::huntingSettings(double duration) const {
  HuntingSettings s;
  if (!std::isfinite(duration) || duration <= 0)
    throw InputError("--duration: must be a finite number of seconds > 0");
  if (!std::isfinite(step) || step <= 0) throw InputError("--step: must be a finite time > 0");
  if (!(tolerance >= 1e-13 && tolerance < 1))
    throw InputError("--tolerance: must lie in [1e-13, 1)");
  s.duration = duration;
  s.integrator = integratorKind();
  s.rk4_step = step;
  s.rtol = tolerance;
  return s;
}

nlohmann::ordered_json NonlinearCliOptions::describe(const NonlinearSetup& s) const {
  nlohmann::ordered_json j;
  j["geometry"] = s.geometry->describe();
  j["flange_clearance_ft"] = s.geometry->maxLateral() / kMetresPerFoot;
  j["creep_coefficients"] =
      creep_kind == "hertz-kalker"
          ? "Hertz/Kalker per wheel, tabulated in the rolling curvature, times creep_factor"
      : creep_kind == "hertz-kalker-exact"
          ? "Hertz/Kalker per wheel and evaluation, times creep_factor"
          : "constant (parameter set's f11..f33 times creep_factor)";
  j["saturation"] = !no_saturation;
  j["bearing_friction"] = !no_bearing_friction;
  j["listing_mode"] = listing_mode;
  j["integrator"] = integratorKind() == IntegratorKind::Rk4 ? "rk4" : "adaptive";
  if (integratorKind() == IntegratorKind::Rk4)
    j["step_s"] = step;
  else
    j["tolerance"] = tolerance;
  return j;
}

void addNonlinearOptions(CLI::App& cmd, NonlinearCliOptions& o, const std::string& step_flag) {
  auto* g = "Nonlinear model";
  cmd.add_flag("--listing-mode", o.listing_mode,
               "Reproduce NLINMOD as printed: forces frozen over each RK4 step, BEAR's signs, "
               "CREEP's saturation branch (implies --integrator rk4)")
      ->group(g);
  cmd.add_option("--integrator", o.integrator,
                 "rk4 (fixed step, as NLINMOD) or adaptive "
                 "(Dormand-Prince 5(4))")
      ->check(CLI::IsMember({"rk4", "adaptive"}))
      ->capture_default_str()
      ->group(g);
  if (!step_flag.empty())
    cmd.add_option(step_flag, o.step, "RK4 step, s")->capture_default_str()->group(g);
  o.tolerance_option =
      cmd.add_option("--tolerance", o.tolerance,
                     "Adaptive integrator's relative tolerance (validate's hunting-speed table: "
                     "1e-5 unless given, which gives the speeds of 1e-7)")
          ->capture_default_str()
          ->group(g);
  cmd.add_option("--flange-clearance", o.flange_clearance,
                 "Conical geometry's lateral range, in --units (default 0.137 in model scale: "
                 "the contact table's flange jump, 0.685 in full size)")
      ->group(g);
  cmd.add_option("--geometry", o.geometry_kind,
                 "conical: the linear model's cone (to --flange-clearance); table: the thesis's "
                 "Appendix C contact table")
      ->check(CLI::IsMember({"conical", "table"}))
      ->capture_default_str()
      ->group(g);
  cmd.add_option("--creep", o.creep_kind,
                 "constant: the parameter set's f11..f33; hertz-kalker: per wheel from the contact "
                 "(tabulated in its rolling curvature); hertz-kalker-exact: recomputed per "
                 "wheel and evaluation as NLINMOD does")
      ->check(CLI::IsMember({"constant", "hertz-kalker", "hertz-kalker-exact"}))
      ->capture_default_str()
      ->group(g);
  cmd.add_flag("--no-saturation", o.no_saturation, "Linear (unsaturated) creep forces")->group(g);
  cmd.add_flag("--no-bearing-friction", o.no_bearing_friction, "No Coulomb bearing friction")
      ->group(g);
}

void requireStableRk4Step(const std::string& option, double step, const Rk4StabilityLimit& limit,
                          const std::string& model) {
  if (step <= limit.max_step) return;
  std::ostringstream why;
  why << option << ": " << step << " s is beyond fixed-step RK4's stability limit of "
      << limit.max_step << " s for the " << model
      << " (its fastest eigenvalue has |lambda| = " << limit.fastest_eigenvalue
      << " 1/s, and RK4 needs |h lambda| <= " << kRk4RealAxisLimit
      << "); the run would diverge numerically. Give a smaller " << option;
  throw InputError(why.str());
}

NonlinearSetup makeSetup(const NonlinearCliOptions& o, const CommonOptions& c,
                         const Parameters& p) {
  return makeNonlinearSetup(p, o.modelOptions(), o.geometry(c));
}

}  // namespace rrw::cli
