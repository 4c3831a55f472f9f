#include "rrw/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "rrw/parameters.hpp"  // InputError

namespace rrw {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& step, int err) {
  throw InputError(path.string() + ": cannot save (" + step + ": " + std::strerror(err) + ")");
}

// The file a path finally names: symbolic links followed (relative ones from their own
// directory), a dangling one to where it points. Loops stop after 40 links, as the kernel does.
std::filesystem::path finalTarget(std::filesystem::path p) {
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!std::filesystem::is_symlink(p, ec)) return p;
    const std::filesystem::path next = std::filesystem::read_symlink(p, ec);
    if (ec) return p;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  fail(p, "following links", ELOOP);
}

// The process's umask without changing it (umask(2) can only be read by setting it, which races
// with other threads creating files): Linux reports it in /proc/self/status.
mode_t currentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0)
      return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  return 022;
}

void writeAll(int fd, std::string_view contents, const std::filesystem::path& path) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "write", errno);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

// The target's mode and owner on the new file, so a save neither widens a private file nor
// hands it to whoever saved it.
void copyModeAndOwner(int fd, const std::filesystem::path& target,
                      const std::filesystem::path& shown) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (::fchmod(fd, st.st_mode & 07777) != 0) fail(shown, "keep the file's mode", errno);
    if ((st.st_uid != ::geteuid() || st.st_gid != ::getegid()) &&
        ::fchown(fd, st.st_uid, st.st_gid) != 0)
      fail(shown, "keep the file's owner", errno);
    return;
  }
  if (errno != ENOENT) fail(shown, "stat", errno);
  if (::fchmod(fd, 0666 & ~currentUmask()) != 0) fail(shown, "set the file's mode", errno);
}

void syncDirectory(const std::filesystem::path& dir, const std::filesystem::path& shown) {
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) fail(shown, "open the directory", errno);
  const int syncErr = ::fsync(dfd) == 0 ? 0 : errno;
  const int closeErr = ::close(dfd) == 0 ? 0 : errno;
  // Some file systems cannot sync a directory (EINVAL); the rename is then as durable as it gets.
  if (syncErr != 0 && syncErr != EINVAL) fail(shown, "flush the directory", syncErr);
  if (closeErr != 0) fail(shown, "close the directory", closeErr);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path)
    : path_(path), target_(finalTarget(path)) {
  dir_ = target_.has_parent_path() ? target_.parent_path() : ".";
  tmp_ = (dir_ / ("." + target_.filename().string() + ".XXXXXX")).string();
  fd_ = ::mkostemp(tmp_.data(), O_CLOEXEC);
  if (fd_ < 0) fail(path_, "create a temporary file in " + dir_.string(), errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_.c_str());
  }
}

void AtomicFileWriter::write(std::string_view data) { writeAll(fd_, data, path_); }

void AtomicFileWriter::commit() {
  copyModeAndOwner(fd_, target_, path_);
  if (::fsync(fd_) != 0) fail(path_, "flush to disk", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    fail(path_, "close", err);
  }
  if (::rename(tmp_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    fail(path_, "rename into place", err);
  }
  syncDirectory(dir_, path_);
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  AtomicFileWriter w(path);
  w.write(contents);
  w.commit();
}

}  // namespace rrw
