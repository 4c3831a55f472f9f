// libFuzzer target for WHRAILA1 contact tables (rrw::parseContactTable): the input is the
// table's text. A table it accepts must keep the promises of contact_table.hpp (at least 3
// rows, XW strictly increasing, finite values). Any exception other than InputError is a bug,
// as is a crash, a sanitizer report, a hang or a leak.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rrw/contact_table.hpp"
#include "rrw/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rrw::ContactTable t;
  try {
    t = rrw::parseContactTable(text, "fuzz");
  } catch (const rrw::InputError&) {
    return 0;
  }
  if (t.rows.size() < 3) std::abort();
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const rrw::ContactTableRow& r = t.rows[i];
    if (!(std::isfinite(r.xw) && r.rr > 0 && r.rl > 0)) std::abort();
    if (i > 0 && !(r.xw > t.rows[i - 1].xw)) std::abort();
  }
  if (!std::isfinite(t.step())) std::abort();
  return 0;
}
