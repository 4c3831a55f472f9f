#include "rrw/recording_csv.hpp"

#include <charconv>

namespace rrw {

void writeProcessedCsv(std::ostream& out, const Recording& r, UnitSystem units,
                       const std::vector<std::string>& comments) {
  for (const std::string& c : comments) out << "# " << c << '\n';
  const double len = 1.0 / toSiFactor(Dimension::Length, units);
  const std::string lenLabel(unitLabel(Dimension::Length, units));
  out << "t [s]";
  for (Channel c : kChannels) {
    if (!r.has(c)) continue;
    out << ',' << channelName(c) << " [" << (c == Channel::X ? lenLabel : "rad") << ']';
  }
  out << '\n';
  // to_chars with precision 10: a 10-million-row file writes in seconds, and 10 significant
  // digits hold a 24-bit converter's reading with room to spare.
  char buf[400];
  for (std::size_t i = 0; i < r.size(); ++i) {
    char* p = buf;
    p = std::to_chars(p, buf + 64, r.t[i], std::chars_format::general, 10).ptr;
    for (Channel c : kChannels) {
      if (!r.has(c)) continue;
      *p++ = ',';
      const double v = r.channel(c)[i] * (c == Channel::X ? len : 1.0);
      p = std::to_chars(p, p + 64, v, std::chars_format::general, 10).ptr;
    }
    *p++ = '\n';
    out.write(buf, p - buf);
  }
}

}  // namespace rrw
