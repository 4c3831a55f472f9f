#include "rrw/recording_profile.hpp"
#include "rrw/atomic_file.hpp"
#include "rrw/file_input.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "rrw/parameter_file.hpp"
#include "rrw/recording_data.hpp"

namespace rrw {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(std::string_view origin, const std::string& what) {
  throw InputError(std::string(origin) + ": " + what);
}

void onlyKeys(const Json& obj, const std::set<std::string>& keys, std::string_view origin,
              const std::string& where) {
  for (const auto& [key, _] : obj.items())
    if (!keys.count(key)) fail(origin, where + "unknown key '" + key + "'");
}

const Json& member(const Json& obj, const std::string& key, std::string_view origin,
                   const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) fail(origin, where + "missing key '" + key + "'");
  return *it;
}

double number(const Json& obj, const std::string& key, std::string_view origin,
              const std::string& where) {
  const Json& v = member(obj, key, origin, where);
  if (!v.is_number()) fail(origin, where + key + ": expected a number, got " + v.type_name());
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(origin, where + key + ": must be finite");
  return x;
}

std::string text(const Json& obj, const std::string& key, std::string_view origin,
                 const std::string& where, const std::string& fallback, bool required) {
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required) fail(origin, where + "missing key '" + key + "'");
    return fallback;
  }
  if (!it->is_string()) fail(origin, where + key + ": must be a string");
  return it->get<std::string>();
}

ColumnRef column(const Json& obj, std::string_view origin, const std::string& where) {
  const Json& v = member(obj, "column", origin, where);
  ColumnRef c;
  if (v.is_string()) {
    c.name = v.get<std::string>();
    if (c.name.empty()) fail(origin, where + "column: the name is empty");
  } else if (v.is_number_integer()) {
    const auto i = v.get<long long>();
    if (i < 1 || i > 100000)
      fail(origin, where + "column: a position counts from 1 (got " + std::to_string(i) + ")");
    c.index = static_cast<int>(i);
  } else {
    fail(origin, where + "column: a header name (string) or a 1-based position (integer)");
  }
  return c;
}

Json columnJson(const ColumnRef& c) { return c.index > 0 ? Json(c.index) : Json(c.name); }

}  // namespace

std::string_view sensorKey(Sensor s) {
  switch (s) {
    case Sensor::LateralFront: return "lateral_front";
    case Sensor::LateralRear: return "lateral_rear";
    case Sensor::LongitudinalLeft: return "longitudinal_left";
    case Sensor::LongitudinalRight: return "longitudinal_right";
  }
  return "?";
}

std::string describe(const ColumnRef& c) {
  return c.index > 0 ? "column " + std::to_string(c.index) : "'" + c.name + "'";
}

SensorLayout ImportProfile::layoutSi() const {
  const double f = lengthUnitToMetres(length_unit, "length_unit");
  return {lateral_sensor_spacing * f, sideframe_separation * f};
}

ImportProfile parseImportProfileJson(std::string_view textIn, std::string_view origin) {
  Json doc;
  try {
    doc = Json::parse(textIn.begin(), textIn.end());
  } catch (const Json::exception& e) {
    std::string msg = e.what();
    const auto tag = msg.find("] ");
    fail(origin, "malformed JSON: " + (tag == std::string::npos ? msg : msg.substr(tag + 2)));
  }
  if (!doc.is_object()) fail(origin, "the document must be a JSON object");
  onlyKeys(doc,
           {"format", "format_version", "name", "notes", "delimiter", "length_unit",
            "lateral_sensor_spacing", "sideframe_separation", "time", "sensors"},
           origin, "");
  if (text(doc, "format", origin, "", "", true) != kImportProfileFormat)
    fail(origin, "'format' must be \"" + std::string(kImportProfileFormat) + "\"");
  const Json& version = member(doc, "format_version", origin, "");
  if (!version.is_number_integer() || version.get<long long>() != kImportProfileFormatVersion)
    fail(origin, "unsupported format_version " + version.dump() + " (this program reads " +
                     std::to_string(kImportProfileFormatVersion) + ")");

  ImportProfile p;
  p.name = text(doc, "name", origin, "", "", false);
  p.notes = text(doc, "notes", origin, "", "", false);
  const std::string delim = text(doc, "delimiter", origin, "", "auto", false);
  if (!parseDelimiter(delim, p.delimiter))
    fail(origin, "delimiter: '" + delim + "' is not auto, comma, tab, semicolon or whitespace");
  p.length_unit = text(doc, "length_unit", origin, "", "", true);
  try {
    lengthUnitToMetres(p.length_unit, "length_unit");
  } catch (const InputError& e) {
    fail(origin, e.what());
  }
  p.lateral_sensor_spacing = number(doc, "lateral_sensor_spacing", origin, "");
  p.sideframe_separation = number(doc, "sideframe_separation", origin, "");
  if (p.lateral_sensor_spacing <= 0) fail(origin, "lateral_sensor_spacing: must be > 0");
  if (p.sideframe_separation <= 0) fail(origin, "sideframe_separation: must be > 0");

  const Json& time = member(doc, "time", origin, "");
  if (!time.is_object()) fail(origin, "time: must be an object");
  onlyKeys(time, {"column", "unit", "sample_rate_hz"}, origin, "time: ");
  const bool hasColumn = time.contains("column"), hasRate = time.contains("sample_rate_hz");
  if (hasColumn == hasRate)
    fail(origin, "time: give either \"column\" (a time column) or \"sample_rate_hz\"");
  if (hasColumn) {
    p.has_time_column = true;
    p.time_column = column(time, origin, "time: ");
    p.time_unit = text(time, "unit", origin, "time: ", "s", false);
    try {
      timeUnitToSeconds(p.time_unit, "time: unit");
    } catch (const InputError& e) {
      fail(origin, e.what());
    }
  } else {
    if (time.contains("unit")) fail(origin, "time: \"unit\" belongs with \"column\"");
    p.has_time_column = false;
    p.sample_rate = number(time, "sample_rate_hz", origin, "time: ");
    if (p.sample_rate <= 0 || p.sample_rate > 1e9)
      fail(origin, "time: sample_rate_hz must be > 0 and at most 1e9");
  }

  const Json& sensors = member(doc, "sensors", origin, "");
  if (!sensors.is_object()) fail(origin, "sensors: must be an object");
  std::set<std::string> keys;
  for (Sensor s : kSensors) keys.insert(std::string(sensorKey(s)));
  onlyKeys(sensors, keys, origin, "sensors: ");
  for (Sensor s : kSensors) {
    const std::string where = "sensors." + std::string(sensorKey(s)) + ": ";
    const Json& j = member(sensors, std::string(sensorKey(s)), origin, "sensors: ");
    if (!j.is_object()) fail(origin, where + "must be an object");
    onlyKeys(j, {"column", "gain", "offset", "sign"}, origin, where);
    SensorCalibration& c = p.sensor(s);
    c.column = column(j, origin, where);
    c.gain = number(j, "gain", origin, where);
    if (c.gain == 0) fail(origin, where + "gain: must not be 0");
    c.offset = j.contains("offset") ? number(j, "offset", origin, where) : 0.0;
    c.sign = j.contains("sign") ? number(j, "sign", origin, where) : 1.0;
    if (c.sign != 1.0 && c.sign != -1.0) fail(origin, where + "sign: must be 1 or -1");
  }
  return p;
}

std::string toImportProfileJson(const ImportProfile& p) {
  Json doc;
  doc["format"] = kImportProfileFormat;
  doc["format_version"] = kImportProfileFormatVersion;
  doc["name"] = p.name;
  doc["notes"] = p.notes;
  doc["delimiter"] = delimiterName(p.delimiter);
  doc["length_unit"] = p.length_unit;
  doc["lateral_sensor_spacing"] = p.lateral_sensor_spacing;
  doc["sideframe_separation"] = p.sideframe_separation;
  Json time = Json::object();
  if (p.has_time_column) {
    time["column"] = columnJson(p.time_column);
    time["unit"] = p.time_unit;
  } else {
    time["sample_rate_hz"] = p.sample_rate;
  }
  doc["time"] = std::move(time);
  Json sensors = Json::object();
  for (Sensor s : kSensors) {
    const SensorCalibration& c = p.sensor(s);
    sensors[std::string(sensorKey(s))] = {
        {"column", columnJson(c.column)}, {"gain", c.gain}, {"offset", c.offset}, {"sign", c.sign}};
  }
  doc["sensors"] = std::move(sensors);
  return doc.dump(2) + "\n";
}

ImportProfile loadImportProfile(const std::filesystem::path& path) {
  constexpr std::uintmax_t kMaxBytes = 1u << 20;  // a profile is well under 1 kB
  return parseImportProfileJson(readBoundedFile(path, kMaxBytes, "an import profile"),
                                path.string());
}

void saveImportProfile(const std::filesystem::path& path, const ImportProfile& p) {
  writeFileAtomically(path, toImportProfileJson(p));
}

}  // namespace rrw
