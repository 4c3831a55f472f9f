#include "rrw/resources.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "rrw/parameters.hpp"  // InputError

namespace fs = std::filesystem;

namespace rrw {

namespace {

const char* overrideDir() {
  const char* env = std::getenv("RRW_RESOURCE_DIR");
  return env != nullptr && *env != '\0' ? env : nullptr;
}

// The running program's directory (symbolic links resolved); empty when the system does not say.
fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return exe.parent_path();
}

// The nearest directory at or above `dir` that is a CMake build tree; empty when there is none.
fs::path buildTreeAbove(fs::path dir) {
  std::error_code ec;
  while (!dir.empty()) {
    if (fs::is_regular_file(dir / "CMakeCache.txt", ec)) return dir;
    if (dir == dir.root_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  return {};
}

}  // namespace

std::vector<fs::path> resourceSearchPath() {
  if (const char* env = overrideDir()) return {fs::path(env)};
  std::vector<fs::path> places;
  const fs::path exeDir = executableDir();
  if (exeDir.empty()) return places;
  places.push_back((exeDir / ".." / "share" / "rollerrig").lexically_normal());
  if (const fs::path build = buildTreeAbove(exeDir); !build.empty())
    places.push_back(build / "share" / "rollerrig");
  return places;
}

fs::path resourceDir() {
  const std::vector<fs::path> places = resourceSearchPath();
  if (overrideDir() != nullptr) return places.front();
  std::error_code ec;
  for (const fs::path& place : places)
    if (fs::is_directory(place, ec)) return place;
  std::string looked;
  for (const fs::path& place : places) looked += (looked.empty() ? "" : ", ") + place.string();
  if (looked.empty()) looked = "nowhere: the executable's location is unknown (/proc/self/exe)";
  throw InputError("no resource directory found (looked in " + looked +
                   "); install the package, or set RRW_RESOURCE_DIR to a copy of resources/");
}

fs::path resourcePath(std::string_view relative) {
  const fs::path dir = resourceDir();
  fs::path path = dir / fs::path(relative);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError("resource file " + path.string() + " does not exist" +
                     (overrideDir() != nullptr ? " (RRW_RESOURCE_DIR is set)" : ""));
  }
  return path;
}

}  // namespace rrw
