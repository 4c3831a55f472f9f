// rollerrig-cli critical: the linear critical (hunting) speed.
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "rrw/modal_analysis.hpp"

namespace rrw::cli {
namespace {

struct CriticalOptions {
  CommonOptions common;
  std::string model = "linear";
  double from = 0, to = 0;  // 0: defaults (1 to 100 ft/s)
};

void run(const CriticalOptions& o) {
  const ParameterSet set = o.common.resolveParameters();
  const double from =
      o.from > 0 || o.from < 0 ? o.common.speedToSi(o.from, "--from") : 1.0 * kMetresPerFoot;
  const double to =
      o.to > 0 || o.to < 0 ? o.common.speedToSi(o.to, "--to") : 100.0 * kMetresPerFoot;
  const CriticalSpeed c = linearCriticalSpeed(set.values, from, to);
  if (o.common.json) {
    nlohmann::ordered_json j;
    j["model"] = o.model;
    j["critical_speed_ft_s"] =
        c.speed ? nlohmann::ordered_json(*c.speed / kMetresPerFoot) : nullptr;
    j["critical_speed_m_s"] = c.speed ? nlohmann::ordered_json(*c.speed) : nullptr;
    j["frequency_rad_s"] = c.frequency ? nlohmann::ordered_json(*c.frequency) : nullptr;
    j["unstable_at_start"] = c.unstable_at_start;
    j["from_m_s"] = from;
    j["to_m_s"] = to;
    printJson(j);
    return;
  }
  const auto spd = std::string(unitLabel(Dimension::Speed, o.common.unitSystem()));
  if (c.speed) {
    std::printf("Linear critical speed (%s): %.6f %s, hunting frequency %.4f rad/s\n",
                set.name.c_str(), o.common.speedFromSi(*c.speed), spd.c_str(), *c.frequency);
  } else if (c.unstable_at_start) {
    std::printf("Unstable already at %.6g %s: no crossing inside the range\n",
                o.common.speedFromSi(from), spd.c_str());
  } else {
    std::printf("No crossing between %.6g and %.6g %s: stable over the whole range\n",
                o.common.speedFromSi(from), o.common.speedFromSi(to), spd.c_str());
  }
}

}  // namespace

void registerCriticalCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<CriticalOptions>();
  auto* cmd = app.add_subcommand("critical",
                                 "Critical speed: where the least-damped mode's real "
                                 "part crosses zero");
  addCommonOptions(*cmd, o->common);
  cmd->footer(
      "The largest real part's crossing of zero, refined to 1e-6 ft/s, and the frequency\n"
      "there. JSON: {\"critical_speed_ft_s\", \"critical_speed_m_s\", \"frequency_rad_s\",\n"
      "\"unstable_at_start\", \"from_m_s\", \"to_m_s\"}, nulls when there is no crossing in\n"
      "the range.");
  cmd->add_option("--model", o->model, "Model")
      ->check(CLI::IsMember({"linear"}))
      ->capture_default_str();
  cmd->add_option("--from", o->from, "Lowest speed searched, in --units (default 1 ft/s)");
  cmd->add_option("--to", o->to, "Highest speed searched, in --units (default 100 ft/s)");
  cmd->callback([o, &exitCode] { guarded(exitCode, [&] { run(*o); }); });
}

}  // namespace rrw::cli
