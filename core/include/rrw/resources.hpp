// Where the program's data files (contact tables, presets) live: the environment variable
// RRW_RESOURCE_DIR when set, else the source tree's resources/ (for builds run in place), else
// the installed share/rollerrig under the install prefix.
#pragma once

#include <filesystem>
#include <string_view>

namespace rrw {

// The directory searched, in the order above; the first that exists (RRW_RESOURCE_DIR is taken
// as given, so that a wrong setting is reported rather than silently bypassed). Throws
// InputError when none exists.
std::filesystem::path resourceDir();

// `relative` (e.g. "contact/whraila1_aar_wide_flange_132re.txt") inside resourceDir(); throws
// InputError naming the full path when the file does not exist.
std::filesystem::path resourcePath(std::string_view relative);

}  // namespace rrw
