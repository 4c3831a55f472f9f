// What every program prints for --version: its name and version, the copyright and the licence
// (GPL-3.0-or-later, the licence of the whole work: the GUI links QCustomPlot, GPL-3.0-or-later).
#pragma once

#include <string>
#include <string_view>

namespace rrw {

inline constexpr std::string_view kLicenceId = "GPL-3.0-or-later";

// "<program> <version>", then the copyright line and the GNU licence notice, one per line, ending
// with a newline.
std::string versionText(std::string_view program, std::string_view version);

}  // namespace rrw
