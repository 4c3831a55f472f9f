// Parameter files: JSON with a format version, the unit system the values are written in, and
// every value, in the parameter table's order (stable and diffable, one value per line).
//
// {
//   "format": "rollerrig-parameters", "format_version": 1,
//   "name": "...", "notes": "...", "units": "imperial" | "si",
//   "values": { "half_gauge": 0.5, ... }
// }
//
// A top-level "schema" key (rollerrig-cli's JSON output carries one) is accepted and ignored.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "rrw/parameters.hpp"

namespace rrw {

inline constexpr std::string_view kParameterFormat = "rollerrig-parameters";
inline constexpr int kParameterFormatVersion = 1;

// Parses a parameter file's text. `origin` (a file name) prefixes every message. Throws
// InputError on malformed JSON (with line and column), a wrong format or version, an unknown or
// missing key, a value of the wrong type, a non-finite or physically impossible value.
// `written_in`, when given, receives the unit system the file states its values in.
ParameterSet parseParameterJson(std::string_view text, std::string_view origin,
                                UnitSystem* written_in = nullptr);
std::string toParameterJson(const ParameterSet& set, UnitSystem units);

ParameterSet loadParameterFile(const std::filesystem::path& path, UnitSystem* written_in = nullptr);
// Writes atomically: a temporary file in the same directory, flushed to disk, then renamed over
// `path`, so a crash leaves either the old file or the new one. Throws InputError on failure.
void saveParameterFile(const std::filesystem::path& path, const ParameterSet& set,
                       UnitSystem units);

}  // namespace rrw
