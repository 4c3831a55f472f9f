// Saves: the old file or the new one, with the old file's mode, through symbolic links, and a
// message naming the path and the reason when a save cannot be made.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rrw/atomic_file.hpp"
#include "rrw/parameters.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
using rrw::writeFileAtomically;

using rrw::test::ScratchDir;

namespace {

std::string contentsOf(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

mode_t modeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0);
  return st.st_mode & 07777;
}

}  // namespace

TEST(AtomicFile, KeepsAPrivateFilePrivate) {
  ScratchDir dir;
  const fs::path file = dir.path / "set.rrp.json";
  writeFileAtomically(file, "old\n");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  writeFileAtomically(file, "new\n");
  EXPECT_EQ(contentsOf(file), "new\n");
  EXPECT_EQ(modeOf(file), 0600u);  // a forced 0644 widened it
}

TEST(AtomicFile, ANewFileGetsTheUmasksMode) {
  ScratchDir dir;
  const mode_t old = ::umask(027);
  writeFileAtomically(dir.path / "a.csv", "x\n");
  ::umask(old);
  EXPECT_EQ(modeOf(dir.path / "a.csv"), 0640u);
}

TEST(AtomicFile, WritesThroughASymbolicLink) {
  ScratchDir dir;
  fs::create_directories(dir.path / "real");
  const fs::path target = dir.path / "real" / "set.rrp.json";
  writeFileAtomically(target, "old\n");
  const fs::path link = dir.path / "link.rrp.json";
  fs::create_symlink("real/set.rrp.json", link);  // relative, as users make them
  writeFileAtomically(link, "new\n");
  EXPECT_TRUE(fs::is_symlink(link));  // it was replaced by a plain file
  EXPECT_EQ(contentsOf(target), "new\n");
  // No temporary file is left beside either.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path / "real")) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, ALinkLoopIsAnErrorNotAHang) {
  ScratchDir dir;
  fs::create_symlink("b", dir.path / "a");
  fs::create_symlink("a", dir.path / "b");
  try {
    writeFileAtomically(dir.path / "a", "x");
    FAIL() << "a link loop was written through";
  } catch (const rrw::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("links"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, AFailureNamesThePathTheStepAndTheReason) {
  ScratchDir dir;
  const fs::path missing = dir.path / "no-such-dir" / "x.csv";
  try {
    writeFileAtomically(missing, "x");
    FAIL() << "wrote into a missing directory";
  } catch (const rrw::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(missing.string()), std::string::npos) << m;
    EXPECT_NE(m.find("temporary file"), std::string::npos) << m;
    EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(missing));
}
