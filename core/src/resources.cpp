#include "rrw/resources.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "rrw/parameters.hpp"  // InputError

#ifndef RRW_SOURCE_RESOURCE_DIR
#error "RRW_SOURCE_RESOURCE_DIR must be defined by the build (core/CMakeLists.txt)"
#endif
#ifndef RRW_INSTALL_RESOURCE_DIR
#error "RRW_INSTALL_RESOURCE_DIR must be defined by the build (core/CMakeLists.txt)"
#endif

namespace rrw {

std::filesystem::path resourceDir() {
  if (const char* env = std::getenv("RRW_RESOURCE_DIR"); env != nullptr && *env != '\0')
    return std::filesystem::path(env);
  std::error_code ec;
  const std::filesystem::path source(RRW_SOURCE_RESOURCE_DIR);
  if (std::filesystem::is_directory(source, ec)) return source;
  const std::filesystem::path installed(RRW_INSTALL_RESOURCE_DIR);
  if (std::filesystem::is_directory(installed, ec)) return installed;
  throw InputError("no resource directory: set RRW_RESOURCE_DIR (looked in " + source.string() +
                   " and " + installed.string() + ")");
}

std::filesystem::path resourcePath(std::string_view relative) {
  const std::filesystem::path dir = resourceDir();
  std::filesystem::path path = dir / std::filesystem::path(relative);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    const char* env = std::getenv("RRW_RESOURCE_DIR");
    throw InputError("resource file " + path.string() + " does not exist" +
                     (env != nullptr && *env != '\0' ? " (RRW_RESOURCE_DIR is set)" : ""));
  }
  return path;
}

}  // namespace rrw
