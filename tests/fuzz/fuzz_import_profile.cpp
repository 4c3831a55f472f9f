// libFuzzer target for import profiles (rrw::parseImportProfileJson): the input is the profile's
// JSON. Whatever it accepts must write back (toImportProfileJson) and read again. Any exception
// other than InputError is a bug, as is a crash, a sanitizer report, a hang or a leak.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rrw/parameters.hpp"
#include "rrw/recording_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rrw::ImportProfile p;
  try {
    p = rrw::parseImportProfileJson(text, "fuzz");
  } catch (const rrw::InputError&) {
    return 0;
  }
  (void)rrw::parseImportProfileJson(rrw::toImportProfileJson(p), "round trip");
  return 0;
}
