#include "rrw/file_input.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "rrw/parameters.hpp"  // InputError

namespace rrw {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "named pipe";
  if (S_ISCHR(mode)) return "character device";
  if (S_ISBLK(mode)) return "block device";
  if (S_ISSOCK(mode)) return "socket";
  return "special file";
}

std::string mebibytes(std::uintmax_t bytes) {
  const std::uintmax_t mib = bytes >> 20;
  return mib > 0 ? std::to_string(mib) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

void requireRegularFile(const std::filesystem::path& path, std::string_view what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode))
    throw InputError(path.string() + ": is a directory, not " + std::string(what));
  if (!S_ISREG(st.st_mode))
    throw InputError(path.string() + ": is a " + kindOf(st.st_mode) + ", not a regular file (" +
                     std::string(what) + " must be one)");
}

std::string readBoundedFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                            std::string_view what) {
  requireRegularFile(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
  std::error_code ec;
  const auto claimed = std::filesystem::file_size(path, ec);
  const auto tooLarge = [&] {
    return InputError(path.string() + ": too large for " + std::string(what) + " (limit " +
                      mebibytes(maxBytes) + ")");
  };
  if (!ec && claimed > maxBytes) throw tooLarge();
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) throw tooLarge();
  }
  if (in.bad()) throw InputError(path.string() + ": read error (" + std::strerror(errno) + ")");
  return text;
}

}  // namespace rrw
