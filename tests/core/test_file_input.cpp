// The files a user names: devices, pipes and directories are refused before anything blocks or
// grows, and a size limit holds while reading.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rrw/contact_table.hpp"
#include "rrw/file_input.hpp"
#include "rrw/parameter_file.hpp"
#include "rrw/parameters.hpp"
#include "rrw/recording_profile.hpp"
#include "rrw/recording_readers.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace rrw;

using rrw::test::ScratchDir;

namespace {

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(FileInput, ANamedPipeWithNoWriterIsRefusedNotWaitedOn) {
  ScratchDir dir;
  const fs::path fifo = dir.path / "params.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Before: std::ifstream's open() blocked forever on a pipe nobody writes to.
  for (const std::string& msg :
       {errorOf([&] { loadParameterFile(fifo); }), errorOf([&] { loadImportProfile(fifo); }),
        errorOf([&] { readContactTable(fifo); }), errorOf([&] { readProcessedRecording(fifo); })}) {
    EXPECT_NE(msg.find(fifo.string() + ": is a named pipe, not a regular file"), std::string::npos)
        << msg;
  }
}

TEST(FileInput, ADeviceIsRefusedBeforeAnythingIsRead) {
  // Before: --params /dev/zero read until memory ran out (its size is 0, so no limit applied).
  const std::string msg = errorOf([] { loadParameterFile("/dev/zero"); });
  EXPECT_NE(msg.find("/dev/zero: is a character device, not a regular file"), std::string::npos)
      << msg;
  EXPECT_NE(errorOf([] { readProcessedRecording("/dev/null"); }).find("character device"),
            std::string::npos);
}

TEST(FileInput, ADirectoryIsNamedAsOne) {
  ScratchDir dir;
  EXPECT_NE(errorOf([&] {
              loadParameterFile(dir.path);
            }).find(dir.path.string() + ": is a directory, not a parameter file"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { loadParameterFile(dir.path / "missing.json"); }).find("cannot open"),
            std::string::npos);
}

TEST(FileInput, TheLimitHoldsWhileReadingWhateverTheFileClaims) {
  // /proc files are regular files whose stated size is 0: only a limit kept while reading
  // stops them.
  ASSERT_EQ(fs::file_size("/proc/self/maps"), 0u);
  const std::string msg = errorOf([] { readBoundedFile("/proc/self/maps", 64, "a test file"); });
  EXPECT_NE(msg.find("/proc/self/maps: too large for a test file (limit 64 bytes)"),
            std::string::npos)
      << msg;
  ScratchDir dir;
  const fs::path small = dir.path / "small.txt";
  std::ofstream(small) << "0123456789";
  EXPECT_EQ(readBoundedFile(small, 10, "a test file"), "0123456789");
  EXPECT_NE(errorOf([&] { readBoundedFile(small, 9, "a test file"); }).find("limit 9 bytes"),
            std::string::npos);
}
