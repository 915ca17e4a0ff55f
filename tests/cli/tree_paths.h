#pragma once
// Where the tests that run the built programs find the source tree, the programs and a scratch
// directory of their own. STIFFIS_SOURCE_DIR and STIFFIS_BINARY_DIR come from the target
// stiffis_test_paths (tests/CMakeLists.txt). Shared by the cli tests, which are one binary.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace stiffis::test {

/// The repository's root.
inline const std::string kSource = STIFFIS_SOURCE_DIR;
/// The shipped rule file.
inline const std::string kShipped = kSource + "/rules/ur5e_stability.fcl";

/// The program `name` of this build, or the one the environment variable `variable` names (to
/// run the tests against another build of it, e.g. an installed one).
inline std::string program(const char* variable, const char* name) {
  const char* other = std::getenv(variable);
  return other != nullptr ? other : std::string(STIFFIS_BINARY_DIR) + "/bin/" + name;
}

/// The `stiffis` CLI under test (STIFFIS_CLI_BINARY overrides it).
inline const std::string kStiffis = program("STIFFIS_CLI_BINARY", "stiffis");

/// An empty directory of the running test, under the build tree (its suite and name: unique in
/// the binary, so no two tests share one).
inline std::filesystem::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(STIFFIS_BINARY_DIR) / "tests" /
                                    "cli_scratch" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The permission bits of `p`; a failed stat fails the running test.
inline mode_t mode_of(const std::filesystem::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

}  // namespace stiffis::test
