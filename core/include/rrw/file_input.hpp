// Opening the files a user names: parameter files, import profiles, contact tables, recordings.
// Only regular files (following links): a named pipe with no writer would block open() forever
// and /dev/zero never ends. Standard input is read only where a command says "-" explicitly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace rrw {

// Throws InputError "<path>: cannot open (<reason>)" when the path does not exist or cannot be
// looked at, "<path>: is a directory, not <what>", or "<path>: is a <kind>, not a regular file"
// for devices, pipes and sockets. Checked with stat(), which never blocks.
void requireRegularFile(const std::filesystem::path& path, std::string_view what);

// The whole of a small file after requireRegularFile. The limit holds while reading, whatever
// size the file claims (a file that grows while it is read, or a /proc file that reports 0):
// InputError "<path>: too large for <what> (limit N MiB)".
std::string readBoundedFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                            std::string_view what);

}  // namespace rrw
