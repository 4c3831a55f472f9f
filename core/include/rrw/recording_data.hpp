// A loaded recording: time and the model's three displacements as columns of doubles, in SI.
// Column storage (not TimeHistory's 7 doubles per sample) keeps a 10-million-row file at
// 32 bytes a row; toTimeHistory() gives the overlay form when it is wanted.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rrw/recording_text.hpp"
#include "rrw/state.hpp"

namespace rrw {

// The model's displacement coordinates (state.hpp): x_T, theta_T, theta_w.
enum class Channel { X = 0, Yaw = 1, Warp = 2 };
inline constexpr std::array<Channel, 3> kChannels{Channel::X, Channel::Yaw, Channel::Warp};
std::string_view channelName(Channel c);  // "x", "yaw", "warp"
bool parseChannel(std::string_view text, Channel& out);
StateIndex stateIndex(Channel c);  // kX, kYaw, kWarp

enum class RecordingKind { Raw, Processed, ThesisOutput };
std::string_view recordingKindName(RecordingKind k);  // "raw", "processed", "thesis-output"

struct Recording {
  std::string source;  // file name(s) it was read from
  RecordingKind kind = RecordingKind::Processed;
  std::vector<double> t;  // s, strictly increasing
  std::array<std::vector<double>, 3> channels;  // m, rad, rad; empty when the file lacks one
  std::vector<std::string> comments;  // header comment lines, '#' removed
  Delimiter delimiter = Delimiter::Comma;
  bool had_header = false;
  SkipReport skipped;  // bad lines left out under BadLinePolicy::Skip

  std::size_t size() const { return t.size(); }
  bool has(Channel c) const { return !channels[static_cast<std::size_t>(c)].empty(); }
  const std::vector<double>& channel(Channel c) const {
    return channels[static_cast<std::size_t>(c)];
  }
  std::vector<double>& channel(Channel c) { return channels[static_cast<std::size_t>(c)]; }
  // A header comment contains "SYNTHETIC": made by a program, not measured.
  bool synthetic() const;
};

// Length, angle and time units as written in headers and profiles, to SI factors.
// Throws InputError naming `what` on an unknown unit.
double lengthUnitToMetres(std::string_view unit, std::string_view what);  // m mm cm ft in
double angleUnitToRadians(std::string_view unit, std::string_view what);  // rad mrad deg
double timeUnitToSeconds(std::string_view unit, std::string_view what);  // s ms

// The recording as model samples: missing channels are 0, velocities are the derivative of
// the quadratic through each sample and its neighbours (one-sided at the ends), since a
// recording measures displacements only.
TimeHistory toTimeHistory(const Recording& r);

}  // namespace rrw
