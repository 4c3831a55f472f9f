// Import profiles: how a raw four-channel recording maps to the rig's transducers.
//
// {
//   "format": "rollerrig-import-profile", "format_version": 1,
//   "name": "...", "notes": "...",
//   "delimiter": "auto",                 // or comma, tab, semicolon, whitespace
//   "length_unit": "in",                 // of gain * reading and of the two lengths below
//   "lateral_sensor_spacing": 10.0,      // b: between the two lateral sensors' points
//   "sideframe_separation": 8.75,        // 2 d: between the sideframes
//   "time": {"column": "time_s", "unit": "s"}     or     "time": {"sample_rate_hz": 200},
//   "sensors": {
//     "lateral_front":      {"column": "lat_front_V", "gain": 0.05, "offset": 5.0, "sign": 1},
//     "lateral_rear":       {...}, "longitudinal_left": {...}, "longitudinal_right": {...}
//   }
// }
//
// A column is a header name (a string) or a 1-based position (an integer). Each sensor's
// displacement, in length_unit, is  sign * gain * (reading - offset): the offset is the reading
// at the truck's centred position, in the reading's own units (volts, counts). The sensors and
// their signs are those of recording_kinematics.hpp.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "rrw/recording_kinematics.hpp"
#include "rrw/recording_text.hpp"

namespace rrw {

inline constexpr std::string_view kImportProfileFormat = "rollerrig-import-profile";
inline constexpr int kImportProfileFormatVersion = 1;

enum class Sensor { LateralFront = 0, LateralRear, LongitudinalLeft, LongitudinalRight };
inline constexpr std::array<Sensor, 4> kSensors{
    Sensor::LateralFront, Sensor::LateralRear, Sensor::LongitudinalLeft, Sensor::LongitudinalRight};
std::string_view sensorKey(Sensor s);  // "lateral_front", ...

struct ColumnRef {
  std::string name;  // header name; used when index == 0
  int index = 0;  // 1-based position, or 0
  bool operator==(const ColumnRef&) const = default;
};
std::string describe(const ColumnRef& c);  // "'lat_V'" or "column 3"

struct SensorCalibration {
  ColumnRef column;
  double gain = 1;  // length_unit per reading unit
  double offset = 0;  // reading at the centred truck
  double sign = 1;  // +1 or -1
  bool operator==(const SensorCalibration&) const = default;
};

struct ImportProfile {
  std::string name;
  std::string notes;
  Delimiter delimiter = Delimiter::Auto;
  std::string length_unit = "in";
  double lateral_sensor_spacing = 0;  // in length_unit
  double sideframe_separation = 0;  // in length_unit
  bool has_time_column = true;
  ColumnRef time_column;
  std::string time_unit = "s";
  double sample_rate = 0;  // Hz, when there is no time column
  std::array<SensorCalibration, 4> sensors;

  SensorCalibration& sensor(Sensor s) { return sensors[static_cast<std::size_t>(s)]; }
  const SensorCalibration& sensor(Sensor s) const { return sensors[static_cast<std::size_t>(s)]; }
  SensorLayout layoutSi() const;  // the two lengths in m
  bool operator==(const ImportProfile&) const = default;
};

// Parses a profile's text; `origin` prefixes messages. Throws InputError on malformed JSON (with
// line and column), a wrong format or version, an unknown or missing key, a wrong type, a gain of
// 0 or non-finite, a sign other than +-1, a length <= 0, a sample rate <= 0, an unknown unit.
ImportProfile parseImportProfileJson(std::string_view text, std::string_view origin);
std::string toImportProfileJson(const ImportProfile& p);
ImportProfile loadImportProfile(const std::filesystem::path& path);
void saveImportProfile(const std::filesystem::path& path, const ImportProfile& p);  // atomic

}  // namespace rrw
