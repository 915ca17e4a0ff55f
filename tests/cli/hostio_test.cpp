// The shared host file I/O (firmware/hostio) in-process: read_file() refuses what is not a
// bounded regular file with the reason, replace_file() replaces OUT atomically and refuses a
// symlinked, hard-linked, read-only or special OUT, leaving it and everything else untouched.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "hostio/read_file.h"
#include "hostio/replace_file.h"
#include "text_files.h"
#include "tree_paths.h"

namespace fs = std::filesystem;
namespace hostio = stiffis::hostio;

namespace {

using stiffis::test::mode_of;
using stiffis::test::read_text;
using stiffis::test::scratch;
using stiffis::test::write_text;

std::string read_error(const fs::path& p, const hostio::ReadLimit& limit) {
  std::string text = "stale";
  std::string error;
  EXPECT_FALSE(hostio::read_file(p.string(), limit, text, error)) << p;
  EXPECT_TRUE(text.empty());
  return error;
}

std::string replace_error(const fs::path& p, const std::string& contents) {
  std::string error;
  EXPECT_FALSE(hostio::replace_file(p.string(), contents, error)) << p;
  return error;
}

// Only the named entries are in `dir`: no temporary file is left behind.
void expect_entries(const fs::path& dir, std::size_t count) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    (void)entry;
    ++n;
  }
  EXPECT_EQ(n, count) << "a temporary file was left in " << dir;
}

}  // namespace

TEST(HostioReadFile, ReadsARegularFileWhole) {
  const fs::path dir = scratch();
  write_text(dir / "a.txt", std::string("x\0y", 3));
  std::string text;
  std::string error;
  ASSERT_TRUE(hostio::read_file((dir / "a.txt").string(), hostio::kRuleFileLimit, text, error))
      << error;
  EXPECT_EQ(text, std::string("x\0y", 3));
}

TEST(HostioReadFile, RefusesDirectoriesDevicesFifosAndMissingFiles) {
  const fs::path dir = scratch();
  EXPECT_EQ(read_error(dir, hostio::kRuleFileLimit), "is a directory");
  EXPECT_EQ(read_error(dir, hostio::kCsvFileLimit), "is a directory");  // streams allowed
  EXPECT_EQ(read_error("/dev/zero", hostio::kRuleFileLimit),
            "is not a regular file (a character device)");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  // Refused at fstat(), without waiting for a writer that never comes.
  EXPECT_EQ(read_error(dir / "fifo", hostio::kConfigFileLimit), "is not a regular file (a FIFO)");
  EXPECT_EQ(read_error(dir / "missing", hostio::kRobotFileLimit), "No such file or directory");
  // A file that cannot be opened: for a non-root user a mode-000 file; root reads it anyway,
  // so there a path through a regular file (ENOTDIR) stands for "open failed with errno".
  write_text(dir / "plain", "x");
  EXPECT_EQ(read_error(dir / "plain" / "x", hostio::kRuleFileLimit), "Not a directory");
  if (::geteuid() != 0) {
    fs::permissions(dir / "plain", fs::perms::none);
    EXPECT_EQ(read_error(dir / "plain", hostio::kRuleFileLimit), "Permission denied");
  }
}

TEST(HostioReadFile, StreamsAreReadToTheirEndButStillBounded) {
  // /dev/zero never ends: with streams allowed the limit stops it, no bad_alloc.
  const hostio::ReadLimit small{"test file", 1000, /*allow_streams=*/true};
  EXPECT_EQ(read_error("/dev/zero", small), "is larger than 1000 bytes, the limit for a test file");
  std::string text;
  std::string error;
  EXPECT_TRUE(hostio::read_file("/dev/null", small, text, error)) << error;
  EXPECT_TRUE(text.empty());
}

TEST(HostioReadFile, AFileOverTheLimitIsRefused) {
  const fs::path dir = scratch();
  write_text(dir / "big.fcl", std::string(hostio::kRuleFileLimit.max_bytes + 1, ' '));
  EXPECT_EQ(read_error(dir / "big.fcl", hostio::kRuleFileLimit),
            "is larger than 4 MiB, the limit for a rule file");
  write_text(dir / "edge.fcl", std::string(hostio::kRuleFileLimit.max_bytes, ' '));
  std::string text;
  std::string error;
  EXPECT_TRUE(hostio::read_file((dir / "edge.fcl").string(), hostio::kRuleFileLimit, text, error));
  EXPECT_EQ(text.size(), hostio::kRuleFileLimit.max_bytes);
}

TEST(HostioReplaceFile, CreatesWithTheUmaskAndReplacesKeepingTheMode) {
  const fs::path dir = scratch();
  const fs::path out = dir / "out.fis";
  std::string error;
  const mode_t mask = ::umask(022);
  ASSERT_TRUE(hostio::replace_file(out.string(), "one", error)) << error;
  EXPECT_EQ(mode_of(out), 0644u);
  ::umask(mask);
  ASSERT_EQ(::chmod(out.c_str(), 0600), 0);
  ASSERT_TRUE(hostio::replace_file(out.string(), "two", error)) << error;
  EXPECT_EQ(read_text(out), "two");
  EXPECT_EQ(mode_of(out), 0600u);
  expect_entries(dir, 1);
}

TEST(HostioReplaceFile, NeverFollowsOrReplacesASymlink) {
  const fs::path dir = scratch();
  write_text(dir / "victim.txt", "precious");
  fs::create_symlink("victim.txt", dir / "out.fis");
  EXPECT_EQ(replace_error(dir / "out.fis", "new"),
            "is a symbolic link (not followed; give the target's path)");
  EXPECT_EQ(read_text(dir / "victim.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir / "out.fis"));
  // A planted link where the old fixed temporary name was is irrelevant now.
  fs::create_symlink("victim.txt", dir / "v.fis.tmp");
  std::string error;
  ASSERT_TRUE(hostio::replace_file((dir / "v.fis").string(), "new", error)) << error;
  EXPECT_EQ(read_text(dir / "victim.txt"), "precious");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "v.fis")));
  expect_entries(dir, 4);
}

TEST(HostioReplaceFile, RefusesHardLinkedReadOnlyAndSpecialTargets) {
  const fs::path dir = scratch();
  write_text(dir / "a.fis", "old");
  fs::create_hard_link(dir / "a.fis", dir / "b.fis");
  EXPECT_EQ(replace_error(dir / "a.fis", "new"),
            "has 2 hard links (replacing it would split it from the others; write to a new name)");
  EXPECT_EQ(read_text(dir / "b.fis"), "old");
  write_text(dir / "ro.fis", "old");
  ASSERT_EQ(::chmod((dir / "ro.fis").c_str(), 0444), 0);
  EXPECT_EQ(replace_error(dir / "ro.fis", "new"), "is read-only");  // also as root
  EXPECT_EQ(read_text(dir / "ro.fis"), "old");
  fs::create_directory(dir / "d.fis");
  EXPECT_EQ(replace_error(dir / "d.fis", "new"), "is a directory");
  EXPECT_EQ(replace_error("/dev/null", "new"), "is not a regular file");
  expect_entries(dir, 4);
}

TEST(HostioReplaceFile, ErrorsCarryTheErrnoText) {
  const fs::path dir = scratch();
  EXPECT_EQ(
      replace_error(dir / "no" / "out.fis", "x"),
      "cannot create a temporary file in " + (dir / "no").string() + ": No such file or directory");
}

// The streaming form (the simulator's --csv, --plot and --record): nothing appears at OUT
// until commit(), an abandoned file leaves OUT as it was, and no temporary file stays behind.
TEST(HostioReplacementFile, OutAppearsOnlyAtCommitAndAnAbandonedOneLeavesNoTrace) {
  const fs::path dir = scratch();
  const fs::path out = dir / "run.csv";
  write_text(out, "previous run");
  std::string error;
  {
    hostio::ReplacementFile file;
    ASSERT_TRUE(file.open(out.string(), error)) << error;
    std::fputs("half a table", file.stream());
    std::fflush(file.stream());
    EXPECT_EQ(read_text(out), "previous run");
    expect_entries(dir, 2);
  }  // destroyed uncommitted: a run that stopped early
  EXPECT_EQ(read_text(out), "previous run");
  expect_entries(dir, 1);
  hostio::ReplacementFile file;
  ASSERT_TRUE(file.open(out.string(), error)) << error;
  std::fputs("index,time_s\n", file.stream());
  ASSERT_TRUE(file.commit(error)) << error;
  EXPECT_EQ(read_text(out), "index,time_s\n");
  EXPECT_EQ(file.stream(), nullptr);
  EXPECT_FALSE(file.commit(error));
  EXPECT_EQ(error, "not open");
  expect_entries(dir, 1);
}
