// Raw four-channel transducer recordings, through an import profile and the sensor kinematics.
#include <array>

#include "recording_reader_common.hpp"
#include "rrw/recording_readers.hpp"

namespace rrw {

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
  const auto onRow = [&](const RowPosition& at, std::span<const double> cells) -> std::optional<RowProblem> {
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
  TextReadResult res = readDelimitedText(in, origin, size_hint, o.text, onLayout, onRow, o.progress);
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
