#include "rrw/recording_data.hpp"

#include <cmath>
#include <numbers>

#include "rrw/units.hpp"

namespace rrw {

std::string_view channelName(Channel c) {
  switch (c) {
    case Channel::X: return "x";
    case Channel::Yaw: return "yaw";
    case Channel::Warp: return "warp";
  }
  return "?";
}

bool parseChannel(std::string_view text, Channel& out) {
  for (Channel c : kChannels)
    if (text == channelName(c)) {
      out = c;
      return true;
    }
  return false;
}

StateIndex stateIndex(Channel c) {
  switch (c) {
    case Channel::X: return kX;
    case Channel::Yaw: return kYaw;
    case Channel::Warp: return kWarp;
  }
  return kX;
}

std::string_view recordingKindName(RecordingKind k) {
  switch (k) {
    case RecordingKind::Raw: return "raw";
    case RecordingKind::Processed: return "processed";
    case RecordingKind::ThesisOutput: return "thesis-output";
  }
  return "?";
}

bool Recording::synthetic() const {
  for (const std::string& c : comments)
    if (c.find("SYNTHETIC") != std::string::npos) return true;
  return false;
}

double lengthUnitToMetres(std::string_view unit, std::string_view what) {
  if (unit == "m") return 1.0;
  if (unit == "mm") return 1e-3;
  if (unit == "cm") return 1e-2;
  if (unit == "ft") return kMetresPerFoot;
  if (unit == "in") return kMetresPerFoot / 12.0;  // 1 in = 0.0254 m exactly
  throw InputError(std::string(what) + ": unknown length unit '" + std::string(unit) +
                   "' (known: m, mm, cm, ft, in)");
}

double angleUnitToRadians(std::string_view unit, std::string_view what) {
  if (unit == "rad") return 1.0;
  if (unit == "mrad") return 1e-3;
  if (unit == "deg") return std::numbers::pi / 180.0;
  throw InputError(std::string(what) + ": unknown angle unit '" + std::string(unit) +
                   "' (known: rad, mrad, deg)");
}

double timeUnitToSeconds(std::string_view unit, std::string_view what) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e-3;
  throw InputError(std::string(what) + ": unknown time unit '" + std::string(unit) +
                   "' (known: s, ms)");
}

namespace {
// Derivative at t[i] of the Lagrange quadratic through (t[a], y[a]), (t[b], y[b]), (t[c], y[c]):
// d/dx of L_a(x) = (x - t_b)(x - t_c) / ((t_a - t_b)(t_a - t_c)), and so on; second-order
// accurate on an uneven grid.
double parabolaSlope(const std::vector<double>& t, const std::vector<double>& y, std::size_t i,
                     std::size_t a, std::size_t b, std::size_t c) {
  const double x = t[i];
  const double wa = ((x - t[b]) + (x - t[c])) / ((t[a] - t[b]) * (t[a] - t[c]));
  const double wb = ((x - t[a]) + (x - t[c])) / ((t[b] - t[a]) * (t[b] - t[c]));
  const double wc = ((x - t[a]) + (x - t[b])) / ((t[c] - t[a]) * (t[c] - t[b]));
  return wa * y[a] + wb * y[b] + wc * y[c];
}

double slope(const std::vector<double>& t, const std::vector<double>& y, std::size_t i) {
  const std::size_t n = t.size();
  if (n < 2) return 0;
  if (n == 2) return (y[1] - y[0]) / (t[1] - t[0]);
  if (i == 0) return parabolaSlope(t, y, 0, 0, 1, 2);
  if (i == n - 1) return parabolaSlope(t, y, i, n - 3, n - 2, n - 1);
  return parabolaSlope(t, y, i, i - 1, i, i + 1);
}
}  // namespace

TimeHistory toTimeHistory(const Recording& r) {
  TimeHistory h(r.size());
  constexpr std::array<std::pair<Channel, int>, 3> kSlots{
      {{Channel::X, kX}, {Channel::Yaw, kYaw}, {Channel::Warp, kWarp}}};
  for (std::size_t i = 0; i < r.size(); ++i) {
    h[i].t = r.t[i];
    for (const auto& [c, k] : kSlots) {
      if (!r.has(c)) continue;
      h[i].q[k] = r.channel(c)[i];
      h[i].q[k + 1] = slope(r.t, r.channel(c), i);
    }
  }
  return h;
}

}  // namespace rrw
