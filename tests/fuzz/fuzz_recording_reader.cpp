// libFuzzer target for the recording readers, the import-profile parser and the decay fit on
// whatever a reader accepts. The first byte picks the reader and its options; the rest is the
// file. Any exception other than InputError (and its RecordingError) is a bug, as is a crash, a
// sanitizer report, a hang or a leak.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "rrw/decay_fit.hpp"
#include "rrw/recording_profile.hpp"
#include "rrw/recording_readers.hpp"

namespace {

const rrw::ImportProfile& profile() {
  static const rrw::ImportProfile p = [] {
    rrw::ImportProfile q;
    q.length_unit = "in";
    q.lateral_sensor_spacing = 10;
    q.sideframe_separation = 8.75;
    q.time_column = {"t", 0};
    q.sensor(rrw::Sensor::LateralFront) = {{"a", 0}, 0.05, 5, 1};
    q.sensor(rrw::Sensor::LateralRear) = {{"", 3}, 0.05, 5, -1};
    q.sensor(rrw::Sensor::LongitudinalLeft) = {{"c", 0}, 0.05, 5, 1};
    q.sensor(rrw::Sensor::LongitudinalRight) = {{"", 5}, 0.05, 5, 1};
    return q;
  }();
  return p;
}

void fit(const rrw::Recording& r) {
  for (rrw::Channel c : rrw::kChannels) {
    if (!r.has(c) || r.size() < 10 || r.size() > 400) continue;
    try {
      rrw::fitDecayingSinusoid(r.t, r.channel(c));
    } catch (const rrw::InputError&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  rrw::RecordingReadOptions o;
  o.text.delimiter = static_cast<rrw::Delimiter>((mode >> 3) % 5);
  o.text.header = static_cast<rrw::HeaderMode>((mode >> 5) % 3);
  o.text.bad_lines = (mode & 0x80) ? rrw::BadLinePolicy::Skip : rrw::BadLinePolicy::Fail;
  if (mode & 0x04) o.sample_rate = 200;
  // Hand-picked processed columns (the import dialog's), by 1-based position and by name, one
  // out of range; the mode byte is used up, so the input's length parity chooses.
  if (size & 1) o.processed_columns = {{{"", 1}, {"x", 0}, {"", 3}, {"", 9}}};
  int progressCalls = 0;
  o.progress = [&](const rrw::ReadProgress&) { return ++progressCalls < 1000; };
  std::istringstream in(text);
  try {
    std::optional<rrw::Recording> r;
    switch (mode & 0x03) {
      case 0: r = rrw::readProcessedRecording(in, "fuzz", o, text.size()); break;
      case 1: r = rrw::readRawRecording(in, "fuzz", profile(), o, text.size()); break;
      case 2: r = rrw::readThesisOutput(in, "fuzz", rrw::Channel::X, o, text.size()); break;
      case 3: {
        const rrw::ImportProfile p = rrw::parseImportProfileJson(text, "fuzz");
        (void)rrw::parseImportProfileJson(rrw::toImportProfileJson(p), "round trip");
        return 0;
      }
    }
    if (r) fit(*r);
  } catch (const rrw::InputError&) {
  }
  return 0;
}
