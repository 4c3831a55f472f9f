// rollerrig-cli simulate: a time history from an initial lateral displacement.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "rrw/csv_export.hpp"
#include "rrw/linear_response.hpp"

namespace rrw::cli {
namespace {

struct SimulateOptions {
  CommonOptions common;
  std::string model = "linear";
  std::string method = "exact";
  double speed = 0, duration = 0, step = 1e-3;
  double x0 = -0.011;  // thesis initial condition, ft (converted when --units si)
  bool x0_given = false;
};

void run(const SimulateOptions& o) {
  const ParameterSet set = o.common.resolveParameters();
  LinearRunSettings s;
  s.speed = o.common.speedToSi(o.speed, "--speed");
  s.duration = o.duration;
  s.step = o.step;
  s.method = o.method == "rk4" ? LinearMethod::Rk4 : LinearMethod::Exact;
  s.initial = State::Zero();
  s.initial[kX] = o.x0_given ? o.common.lengthToSi(o.x0) : -0.011 * kMetresPerFoot;
  if (!std::isfinite(s.initial[kX])) throw InputError("--x0: must be a finite number");
  const TimeHistory h = linearResponse(set.values, s);

  if (!o.common.csv.empty()) {
    std::ostringstream csv;
    writeTimeHistoryCsv(csv, h, o.common.unitSystem());
    writeCsvTarget(o.common.csv, csv.str());
    if (o.common.csv == "-") return;
  }
  const double len = fromSi(1.0, Dimension::Length, o.common.unitSystem());
  double peak = 0;
  for (const Sample& x : h) peak = std::max(peak, std::abs(x.q[kX]));
  const Sample& last = h.back();
  if (o.common.json) {
    printJson({{"model", o.model},
               {"method", o.method},
               {"speed_m_s", s.speed},
               {"speed_ft_s", s.speed / kMetresPerFoot},
               {"samples", h.size()},
               {"duration_s", last.t},
               {"units", unitSystemName(o.common.unitSystem())},
               {"peak_abs_x", peak * len},
               {"final", {{"x", last.q[kX] * len}, {"yaw", last.q[kYaw]}, {"warp", last.q[kWarp]}}}});
    return;
  }
  const auto L = std::string(unitLabel(Dimension::Length, o.common.unitSystem()));
  std::printf("Linear %s response, %s, V = %.6g, %zu samples over %.4g s\n", o.method.c_str(),
              set.name.c_str(), o.speed, h.size(), last.t);
  std::printf("  peak |x| = %.6g %s; at t = %.4g s: x = %.6g %s, yaw = %.6g rad, warp = %.6g rad\n",
              peak * len, L.c_str(), last.t, last.q[kX] * len, L.c_str(), last.q[kYaw],
              last.q[kWarp]);
  std::printf("  (write every sample with --csv FILE)\n");
}

}  // namespace

void registerSimulateCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Time history from an initial lateral displacement");
  addCommonOptions(*cmd, o->common);
  cmd->add_option("--model", o->model, "Model")->check(CLI::IsMember({"linear"}))->capture_default_str();
  cmd->add_option("--speed", o->speed, "Forward speed, in --units")->required();
  cmd->add_option("--duration", o->duration, "Simulated time, s")->required();
  cmd->add_option("--step", o->step, "Output (and RK4) step, s")->capture_default_str();
  cmd->add_option("--x0", o->x0, "Initial lateral displacement, in --units (default -0.011 ft)")
      ->each([o](const std::string&) { o->x0_given = true; });
  cmd->add_option("--method", o->method, "exact: matrix exponential; rk4: LINMOD's integrator")
      ->check(CLI::IsMember({"exact", "rk4"}))
      ->capture_default_str();
  cmd->callback([o, &exitCode] { guarded(exitCode, [&] { run(*o); }); });
}

}  // namespace rrw::cli
