// The recording readers of recording_readers.hpp: processed files, the thesis programs' output
// files, and raw transducer recordings.
#include <algorithm>
#include <array>
#include <cctype>

#include "recording_reader_common.hpp"
#include "rrw/recording_readers.hpp"

namespace rrw {

// Processed recordings (t, x, yaw, warp) and the thesis programs' LAT/YAW/WARP files.
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "x [ft]" or "x (ft)" -> ("x", "ft"); "x" -> ("x", "").
std::pair<std::string, std::string> splitNameUnit(std::string_view header) {
  std::string_view name = header, unit;
  for (auto [open, close] : {std::pair{'[', ']'}, std::pair{'(', ')'}}) {
    const auto a = header.find(open);
    if (a == std::string_view::npos || header.empty() || header.back() != close) continue;
    name = header.substr(0, a);
    unit = header.substr(a + 1, header.size() - a - 2);
    break;
  }
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  while (!unit.empty() && unit.front() == ' ') unit.remove_prefix(1);
  while (!unit.empty() && unit.back() == ' ') unit.remove_suffix(1);
  return {lower(name), std::string(unit)};
}

// Roles: 0 = time, 1 + Channel.
int roleOf(const std::string& name) {
  static const std::array<std::pair<const char*, int>, 9> kNames{{{"t", 0},
                                                                  {"time", 0},
                                                                  {"x", 1},
                                                                  {"x_t", 1},
                                                                  {"lateral", 1},
                                                                  {"yaw", 2},
                                                                  {"theta_t", 2},
                                                                  {"warp", 3},
                                                                  {"theta_w", 3}}};
  for (const auto& [n, role] : kNames)
    if (name == n) return role;
  return -1;
}

const char* roleName(int role) {
  static const std::array<const char*, 4> kRole{"time", "x", "yaw", "warp"};
  return kRole[static_cast<std::size_t>(role)];
}

// Where each role is (0-based cell index, -1 if absent) and its factor to SI.
struct Plan {
  std::array<int, 4> column{-1, -1, -1, -1};
  std::array<double, 4> factor{1, 1, 1, 1};
};

double roleFactor(int role, const std::string& unit, const std::string& what) {
  if (role == 0) return timeUnitToSeconds(unit, what);
  if (role == 1) return lengthUnitToMetres(unit, what);
  return angleUnitToRadians(unit, what);
}

Plan planProcessed(const TextLayout& layout, const RecordingReadOptions& o,
                   const std::string& file) {
  Plan plan;
  const std::array<std::string, 4> defaults{o.time_unit, o.length_unit, o.angle_unit, o.angle_unit};
  const auto isSet = [](const ColumnRef& c) { return c.index > 0 || !c.name.empty(); };
  const bool chosen = std::any_of(o.processed_columns.begin(), o.processed_columns.end(), isSet);
  if (chosen || layout.has_header) {
    if (chosen) {
      for (std::size_t r = 0; r < 4; ++r) {
        const ColumnRef& c = o.processed_columns[r];
        if (isSet(c))
          plan.column[r] = detail::resolveColumn(c, layout, file, roleName(static_cast<int>(r)),
                                                 "the column choice");
      }
    } else {
      plan.column = detectProcessedColumns(layout.column_names, file, layout.header_line);
    }
    for (std::size_t r = 0; r < 4; ++r) {
      if (plan.column[r] < 0) continue;
      const auto cell = static_cast<std::size_t>(plan.column[r]);
      const std::string name = cell < layout.column_names.size() ? layout.column_names[cell] : "";
      const std::string unit = headerUnit(name);
      try {
        plan.factor[r] = roleFactor(static_cast<int>(r), unit.empty() ? defaults[r] : unit, "unit");
      } catch (const InputError& e) {
        throw RecordingError(file, layout.header_line, plan.column[r] + 1, name, e.what());
      }
    }
    if (plan.column[1] < 0 && plan.column[2] < 0 && plan.column[3] < 0)
      throw RecordingError(file, layout.header_line, 0, "",
                           chosen ? "no column chosen for x, yaw or warp"
                                  : "no column named x, yaw or warp (also accepted: x_t, lateral, "
                                    "theta_t, theta_w, with a unit as in 'x [ft]')");
  } else {
    const int first = (layout.columns == 3 && o.sample_rate > 0) ? 1 : 0;
    if (!(layout.columns == 4 || (layout.columns == 3 && o.sample_rate > 0)))
      throw RecordingError(file, 0, 0, "",
                           "without a header row a processed file has the 4 columns t, x, yaw, "
                           "warp (or 3 with a sample rate); this one has " +
                               std::to_string(layout.columns));
    for (int role = first; role < 4; ++role) {
      const auto r = static_cast<std::size_t>(role);
      plan.column[r] = role - first;
      plan.factor[r] = roleFactor(role, defaults[r], "unit");
    }
  }
  if (plan.column[0] < 0 && !(o.sample_rate > 0))
    throw RecordingError(file, layout.header_line, 0, "",
                         chosen ? "no time column chosen and no sample rate given"
                                : "no time column ('t' or 'time') and no sample rate given");
  return plan;
}

std::optional<Recording> readWithPlan(std::istream& in, std::string_view origin,
                                      const RecordingReadOptions& o, std::uint64_t size_hint,
                                      RecordingKind kind,
                                      const std::function<Plan(const TextLayout&)>& makePlan) {
  if (o.sample_rate < 0 || !std::isfinite(o.sample_rate))
    throw InputError(std::string(origin) + ": the sample rate must be a finite number > 0");
  Recording r;
  r.source = std::string(origin);
  r.kind = kind;
  Plan plan;
  const auto onLayout = [&](const TextLayout& layout) {
    plan = makePlan(layout);
    bool keep[3];
    for (std::size_t c = 0; c < 3; ++c) keep[c] = plan.column[c + 1] >= 0;
    detail::reserveColumns(r, layout, keep);
  };
  const double dt = o.sample_rate > 0 ? 1.0 / o.sample_rate : 0.0;
  const auto onRow = [&](const RowPosition& at,
                         std::span<const double> cells) -> std::optional<RowProblem> {
    const double t = plan.column[0] >= 0
                         ? cells[static_cast<std::size_t>(plan.column[0])] * plan.factor[0]
                         : static_cast<double>(at.data_row) * dt;
    if (plan.column[0] >= 0)
      if (auto p = detail::checkTime(t, r.t, plan.column[0] + 1)) return p;
    r.t.push_back(t);
    for (std::size_t c = 0; c < 3; ++c)
      if (plan.column[c + 1] >= 0)
        r.channels[c].push_back(cells[static_cast<std::size_t>(plan.column[c + 1])] *
                                plan.factor[c + 1]);
    return std::nullopt;
  };
  TextReadResult res =
      readDelimitedText(in, origin, size_hint, o.text, onLayout, onRow, o.progress);
  if (res.cancelled) return std::nullopt;
  detail::takeTextLayout(r, std::move(res));
  return r;
}

}  // namespace

std::array<int, 4> detectProcessedColumns(const std::vector<std::string>& header,
                                          std::string_view file, std::uint64_t header_line) {
  std::array<int, 4> column{-1, -1, -1, -1};
  for (std::size_t i = 0; i < header.size(); ++i) {
    const int role = roleOf(splitNameUnit(header[i]).first);
    if (role < 0) continue;
    const auto r = static_cast<std::size_t>(role);
    const int col = static_cast<int>(i) + 1;
    if (column[r] >= 0)
      throw RecordingError(std::string(file), header_line, col, header[i],
                           std::string("a second ") + roleName(role) + " column (the first is " +
                               std::to_string(column[r] + 1) + ")");
    column[r] = static_cast<int>(i);
  }
  return column;
}

std::string headerUnit(std::string_view header) { return splitNameUnit(header).second; }

std::optional<Recording> readProcessedRecording(std::istream& in, std::string_view origin,
                                                const RecordingReadOptions& options,
                                                std::uint64_t size_hint) {
  const std::string file(origin);
  return readWithPlan(in, origin, options, size_hint, RecordingKind::Processed,
                      [&](const TextLayout& l) { return planProcessed(l, options, file); });
}

std::optional<Recording> readProcessedRecording(const std::filesystem::path& path,
                                                const RecordingReadOptions& options) {
  auto f = detail::openRecordingFile(path);
  return readProcessedRecording(f.stream, path.string(), options, f.size);
}

std::optional<Channel> thesisOutputChannel(const std::filesystem::path& path) {
  const std::string stem = lower(path.stem().string());
  if (stem == "lat") return Channel::X;
  if (stem == "yaw") return Channel::Yaw;
  if (stem == "warp") return Channel::Warp;
  return std::nullopt;
}

std::optional<Recording> readThesisOutput(std::istream& in, std::string_view origin,
                                          Channel channel, const RecordingReadOptions& options,
                                          std::uint64_t size_hint) {
  const std::string file(origin);
  RecordingReadOptions o = options;
  o.sample_rate = 0;  // these files always carry T
  const auto role = static_cast<std::size_t>(channel) + 1;
  return readWithPlan(
      in, origin, o, size_hint, RecordingKind::ThesisOutput, [&](const TextLayout& layout) {
        if (layout.columns != 2)
          throw RecordingError(file, layout.has_header ? layout.header_line : 0, 0, "",
                               "a LAT/YAW/WARP file has 2 columns (time, value); this one has " +
                                   std::to_string(layout.columns));
        Plan plan;
        plan.column[0] = 0;
        plan.column[role] = 1;
        plan.factor[0] = timeUnitToSeconds(o.time_unit, "time unit");
        plan.factor[role] = channel == Channel::X ? lengthUnitToMetres(o.length_unit, "length unit")
                                                  : angleUnitToRadians(o.angle_unit, "angle unit");
        return plan;
      });
}

std::optional<Recording> readThesisOutput(const std::filesystem::path& path,
                                          const RecordingReadOptions& options,
                                          std::optional<Channel> channel) {
  if (!channel) channel = thesisOutputChannel(path);
  if (!channel)
    throw InputError(path.string() +
                     ": cannot tell from the name whether it is LAT, YAW or WARP; say which");
  auto f = detail::openRecordingFile(path);
  return readThesisOutput(f.stream, path.string(), *channel, options, f.size);
}

std::optional<Recording> readThesisOutputSet(const std::filesystem::path& lat,
                                             const std::filesystem::path& yaw,
                                             const std::filesystem::path& warp,
                                             const RecordingReadOptions& options) {
  auto merged = readThesisOutput(lat, options, Channel::X);
  if (!merged) return std::nullopt;
  merged->source = lat.string() + ", " + yaw.string() + ", " + warp.string();
  for (const auto& [path, c] : {std::pair{yaw, Channel::Yaw}, std::pair{warp, Channel::Warp}}) {
    auto part = readThesisOutput(path, options, c);
    if (!part) return std::nullopt;
    if (part->t.size() != merged->t.size())
      throw InputError(path.string() + ": " + std::to_string(part->t.size()) + " rows, but " +
                       lat.string() + " has " + std::to_string(merged->t.size()) +
                       ": not the files of one run");
    const auto d = std::mismatch(part->t.begin(), part->t.end(), merged->t.begin());
    if (d.first != part->t.end())
      throw InputError(path.string() + ": data row " +
                       std::to_string(d.first - part->t.begin() + 1) +
                       " has t = " + detail::formatNumber(*d.first) + " where " + lat.string() +
                       " has " + detail::formatNumber(*d.second) + ": not the files of one run");
    merged->channel(c) = std::move(part->channel(c));
    merged->skipped.count += part->skipped.count;
  }
  return merged;
}

// Raw four-channel transducer recordings, through an import profile and the sensor kinematics.
std::optional<Recording> readRawRecording(std::istream& in, std::string_view origin,
                                          const ImportProfile& profile,
                                          const RecordingReadOptions& options,
                                          std::uint64_t size_hint) {
  const std::string file(origin);
  const SensorLayout geometry = profile.layoutSi();
  if (!(geometry.lateral_spacing > 0) || !(geometry.sideframe_separation > 0))
    throw InputError(file + ": the profile's sensor spacing and sideframe separation must be > 0");
  const double toMetres = lengthUnitToMetres(profile.length_unit, "profile length_unit");
  const double toSeconds =
      profile.has_time_column ? timeUnitToSeconds(profile.time_unit, "profile time unit") : 1.0;
  if (!profile.has_time_column && !(profile.sample_rate > 0))
    throw InputError(file + ": the profile has neither a time column nor a sample rate");

  RecordingReadOptions o = options;
  if (profile.delimiter != Delimiter::Auto) o.text.delimiter = profile.delimiter;

  Recording r;
  r.source = file;
  r.kind = RecordingKind::Raw;
  int timeColumn = -1;
  std::array<int, 4> sensorColumn{};
  std::array<double, 4> scale{};  // sign * gain * (length unit -> m)
  std::array<double, 4> offset{};
  const auto onLayout = [&](const TextLayout& layout) {
    if (profile.has_time_column)
      timeColumn = detail::resolveColumn(profile.time_column, layout, file, "the time");
    for (Sensor s : kSensors) {
      const auto i = static_cast<std::size_t>(s);
      const SensorCalibration& c = profile.sensor(s);
      sensorColumn[i] =
          detail::resolveColumn(c.column, layout, file, "sensor " + std::string(sensorKey(s)));
      scale[i] = c.sign * c.gain * toMetres;
      offset[i] = c.offset;
    }
    bool keep[3] = {true, true, true};
    detail::reserveColumns(r, layout, keep);
  };
  const double dt = profile.has_time_column ? 0.0 : 1.0 / profile.sample_rate;
  const auto onRow = [&](const RowPosition& at,
                         std::span<const double> cells) -> std::optional<RowProblem> {
    const double t = timeColumn >= 0 ? cells[static_cast<std::size_t>(timeColumn)] * toSeconds
                                     : static_cast<double>(at.data_row) * dt;
    if (timeColumn >= 0)
      if (auto p = detail::checkTime(t, r.t, timeColumn + 1)) return p;
    std::array<double, 4> d{};
    for (std::size_t i = 0; i < 4; ++i) {
      d[i] = scale[i] * (cells[static_cast<std::size_t>(sensorColumn[i])] - offset[i]);
      if (!std::isfinite(d[i]))
        return RowProblem{sensorColumn[i] + 1, "the calibrated displacement overflows"};
    }
    const TruckDisplacement truck = truckFromSensors({d[0], d[1], d[2], d[3]}, geometry);
    r.t.push_back(t);
    r.channel(Channel::X).push_back(truck.x);
    r.channel(Channel::Yaw).push_back(truck.yaw);
    r.channel(Channel::Warp).push_back(truck.warp);
    return std::nullopt;
  };
  TextReadResult res =
      readDelimitedText(in, origin, size_hint, o.text, onLayout, onRow, o.progress);
  if (res.cancelled) return std::nullopt;
  detail::takeTextLayout(r, std::move(res));
  return r;
}

std::optional<Recording> readRawRecording(const std::filesystem::path& path,
                                          const ImportProfile& profile,
                                          const RecordingReadOptions& options) {
  auto f = detail::openRecordingFile(path);
  return readRawRecording(f.stream, path.string(), profile, options, f.size);
}

}  // namespace rrw
