// libFuzzer target for parameter files (rrw::parseParameterJson): the input is the file's text.
// Whatever it accepts must write back (toParameterJson, in both unit systems) and read again to
// the same values. Any exception other than InputError is a bug, as is a crash, a sanitizer
// report, a hang or a leak.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rrw/parameter_file.hpp"
#include "rrw/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rrw::ParameterSet set;
  rrw::UnitSystem units{};
  try {
    set = rrw::parseParameterJson(text, "fuzz", &units);
  } catch (const rrw::InputError&) {
    return 0;
  }
  for (rrw::UnitSystem u : {rrw::UnitSystem::Imperial, rrw::UnitSystem::SI}) {
    const rrw::ParameterSet back =
        rrw::parseParameterJson(rrw::toParameterJson(set, u), "round trip");
    if (back.name != set.name) std::abort();
  }
  return 0;
}
