// Saving a file so that a crash, a full disk or a failed write leaves either the old file or the
// new one, never a mix (every saver uses it: parameter files, import profiles, CSV exports,
// autosaves, synthetic recordings).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace rrw {

// Writes `contents` to a temporary file beside the target, flushes it to disk, gives it the
// target's mode and owner (a new file: 0666 less the process umask), renames it over the target
// and flushes the directory, checking every call. A symbolic link is written through: its final
// target is replaced and the link stays. Throws InputError naming the path, the step and the
// system's reason.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

// The same, written as it comes (memory flat in the file's length): write() appends to the
// temporary file, commit() puts it in place; destroyed uncommitted, the temporary file goes and
// the target is untouched. Throws InputError as writeFileAtomically does.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(const std::filesystem::path& path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  void write(std::string_view data);
  void commit();

 private:
  std::filesystem::path path_, target_, dir_;
  std::string tmp_;
  int fd_ = -1;
};

}  // namespace rrw
