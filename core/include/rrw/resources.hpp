// Where the program's data files (contact tables, example recordings) live. The installed
// layout is found relative to the running executable, so a package or a `cmake --install` to
// any prefix works without configuration; no path of the source tree is compiled in.
//
// Searched in this order, the first that exists wins:
//   1. $RRW_RESOURCE_DIR, an explicit override, taken as given (a wrong setting is reported
//      rather than silently bypassed);
//   2. <directory of the executable>/../share/rollerrig (the installed layout: /usr/bin and
//      /usr/share/rollerrig);
//   3. when the executable runs from a CMake build tree (the nearest directory above it holding
//      CMakeCache.txt), that tree's share/rollerrig, which the build links to the source's
//      resources/.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace rrw {

// The directory searched, in the order above. Throws InputError, listing every place searched,
// when none exists.
std::filesystem::path resourceDir();

// The places resourceDir() tries, in order (the environment variable's only when it is set).
std::vector<std::filesystem::path> resourceSearchPath();

// `relative` (e.g. "contact/whraila1_aar_wide_flange_132re.txt") inside resourceDir(); throws
// InputError naming the full path when the file does not exist.
std::filesystem::path resourcePath(std::string_view relative);

}  // namespace rrw
