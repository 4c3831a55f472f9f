// Readers for the three kinds of recording file, all streaming through recording_text.hpp:
//
//  * raw four-channel transducer recordings, mapped by an import profile (recording_profile.hpp)
//    and converted to x, yaw, warp by the kinematics of recording_kinematics.hpp;
//  * processed files with columns t, x, yaw, warp: names from the header (t|time, x|x_t|lateral,
//    yaw|theta_t, warp|theta_w, any case), each optionally with a unit, "x [ft]" or "x (mm)";
//    columns without a unit take the options' units; other columns (xdot, ...) are ignored, so
//    `rollerrig-cli simulate --csv` output reads as it is. Without a header: t, x, yaw, warp (or
//    x, yaw, warp with a sample rate);
//  * the thesis programs' output files LAT, YAW and WARP (LINMOD/NLINMOD, appendices: WRITE of
//    T and Q(1), Q(3), Q(5) with FORMAT(4X,F10.7,4X,F15.7)): two columns, time and the value, x
//    in ft (the programs' units, options.length_unit), yaw and warp in rad.
//
// Every reader returns its Recording in SI, or nothing when the progress callback cancelled.
// Errors are RecordingError (file, line, column). Time must strictly increase: a repeated or
// decreasing time is a bad line. Memory: the kept columns as doubles (32 bytes a row), reserved
// once from the file size.
#pragma once

#include <array>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "rrw/recording_data.hpp"
#include "rrw/recording_profile.hpp"

namespace rrw {

struct RecordingReadOptions {
  TextReadOptions text;  // for raw files, a profile's delimiter other than auto wins
  double sample_rate = 0;  // Hz; used only by a processed file without a time column
  std::string length_unit = "ft";  // of unit-less x columns (processed, thesis output)
  std::string angle_unit = "rad";  // of unit-less yaw and warp columns
  std::string time_unit = "s";  // of a unit-less time column
  // Processed files: the columns of t, x, yaw, warp chosen by hand (a header name or a 1-based
  // position, as in a profile). When any is set these are the columns and the unset ones are
  // absent; when none is set the header's names decide (detectProcessedColumns). A chosen
  // column's unit is its header's ("x [mm]"), else the unit above.
  std::array<ColumnRef, 4> processed_columns{};
  ReadProgressCallback progress;
};

// The processed reader's choice from header names: the 0-based cell of t, x, yaw, warp, or -1.
// Throws RecordingError (at `header_line`) when a role is named twice.
std::array<int, 4> detectProcessedColumns(const std::vector<std::string>& header,
                                          std::string_view file = {},
                                          std::uint64_t header_line = 0);
// The unit a header cell names: "x [ft]" and "x (ft)" give "ft", "x" gives "".
std::string headerUnit(std::string_view header);

std::optional<Recording> readProcessedRecording(std::istream& in, std::string_view origin,
                                                const RecordingReadOptions& options,
                                                std::uint64_t size_hint = 0);
std::optional<Recording> readProcessedRecording(const std::filesystem::path& path,
                                                const RecordingReadOptions& options = {});

std::optional<Recording> readRawRecording(std::istream& in, std::string_view origin,
                                          const ImportProfile& profile,
                                          const RecordingReadOptions& options,
                                          std::uint64_t size_hint = 0);
std::optional<Recording> readRawRecording(const std::filesystem::path& path,
                                          const ImportProfile& profile,
                                          const RecordingReadOptions& options = {});

// LAT -> x, YAW -> yaw, WARP -> warp (file name without extension, any case); nothing otherwise.
std::optional<Channel> thesisOutputChannel(const std::filesystem::path& path);

std::optional<Recording> readThesisOutput(std::istream& in, std::string_view origin,
                                          Channel channel, const RecordingReadOptions& options,
                                          std::uint64_t size_hint = 0);
// `channel` defaults to the one the file name says; InputError when neither tells.
std::optional<Recording> readThesisOutput(const std::filesystem::path& path,
                                          const RecordingReadOptions& options = {},
                                          std::optional<Channel> channel = {});
// The three files of one run merged; InputError when their times differ.
std::optional<Recording> readThesisOutputSet(const std::filesystem::path& lat,
                                             const std::filesystem::path& yaw,
                                             const std::filesystem::path& warp,
                                             const RecordingReadOptions& options = {});

}  // namespace rrw
