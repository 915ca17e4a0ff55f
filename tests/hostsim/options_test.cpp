#include "sim/options.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace stiffis::hostsim {
namespace {

std::optional<Options> parse(std::vector<std::string> args, std::string& error) {
  static char program[] = "stiffis-hostsim";
  std::vector<char*> argv{program};
  for (auto& a : args) argv.push_back(a.data());
  bool help = false;
  return parse_options(static_cast<int>(argv.size()), argv.data(), error, help);
}

TEST(Options, ParsesAFullCommandLine) {
  std::string error;
  const auto o = parse({"--config",  "x.conf",         "--rate",
                        "2000",      "--trajectory",   "postures,polish,csv:a.csv",
                        "--samples", "10000",          "--load",
                        "1,-50,2",   "--damping",      "0.04",
                        "--faults",  "drop=3,stall=1", "--stall-ms",
                        "40",        "--noise",        "6",
                        "--table",   "--no-progress"},
                       error);
  ASSERT_TRUE(o.has_value()) << error;
  EXPECT_EQ(o->config_path, "x.conf");
  EXPECT_DOUBLE_EQ(o->rate_hz, 2000.0);
  ASSERT_EQ(o->trajectory.size(), 3u);
  EXPECT_EQ(o->trajectory[1].kind, TrajectoryKind::kPolish);
  EXPECT_EQ(o->trajectory[2].csv_path, "a.csv");
  EXPECT_EQ(o->samples, 10000u);
  EXPECT_DOUBLE_EQ((*o->load_n)[1], -50.0);
  EXPECT_DOUBLE_EQ(*o->damping, 0.04);
  EXPECT_EQ(o->faults.count[static_cast<std::size_t>(FaultKind::kDrop)], 3u);
  EXPECT_EQ(o->faults.stall_ms, 40u);
  EXPECT_EQ(o->faults.noise_per_sample, 6u);
  EXPECT_TRUE(o->table);
  EXPECT_FALSE(o->progress);
}

TEST(Options, RefusesBadValuesNamingTheFlag) {
  std::string error;
  EXPECT_FALSE(parse({"--rate", "100"}, error));
  EXPECT_NE(error.find("--config FILE is required"), std::string::npos);
  EXPECT_FALSE(parse({"--config", "c", "--rate", "-5"}, error));
  EXPECT_NE(error.find("--rate"), std::string::npos);
  EXPECT_FALSE(parse({"--config", "c", "--trajectory", "circle"}, error));
  EXPECT_NE(error.find("unknown 'circle'"), std::string::npos);
  EXPECT_FALSE(parse({"--config", "c", "--load", "1,2"}, error));
  EXPECT_FALSE(parse({"--config", "c", "--bogus"}, error));
  // The programs' one parser words it (hostio/command_line.h); it was "unknown option".
  EXPECT_NE(error.find("unknown flag '--bogus'"), std::string::npos) << error;
  EXPECT_FALSE(parse({"--config"}, error));
  EXPECT_EQ(error, "option '--config' needs a value (FILE) (see --help)");
  EXPECT_FALSE(parse({"--config", "c", "--rate=fast"}, error));
  EXPECT_EQ(error, "--rate: expected a rate in (0, 20000] Hz, got 'fast'");
  EXPECT_FALSE(parse({"--config", "c", "--table=yes"}, error));
  EXPECT_EQ(error, "flag '--table' takes no value (see --help)");
  EXPECT_FALSE(parse({"--config", "c", "stray"}, error));
  EXPECT_EQ(error, "unexpected argument 'stray' (see --help)");
}

TEST(Options, TakesBothValueSpellingsAndTheLastOfARepeat) {
  std::string error;
  const auto o = parse(
      {"--config=x.conf", "--rate", "100", "--rate=250", "--seed=18446744073709551615"}, error);
  ASSERT_TRUE(o.has_value()) << error;
  EXPECT_EQ(o->config_path, "x.conf");
  EXPECT_DOUBLE_EQ(o->rate_hz, 250.0);
  EXPECT_EQ(o->seed, UINT64_MAX);
}

// Every option --help documents is one the parser knows, spelled the same.
TEST(Options, EveryDocumentedOptionIsAccepted) {
  const std::string usage = usage_text();
  std::size_t documented = 0;
  for (std::size_t at = usage.find("\n  --"); at != std::string::npos;
       at = usage.find("\n  --", at + 1)) {
    const std::size_t start = at + 3;
    const std::size_t end = usage.find_first_of(" \n", start);
    const std::string option = usage.substr(start, end - start);
    std::string error;
    (void)parse({"--config", "c", option, "1"}, error);
    EXPECT_EQ(error.find("unknown flag"), std::string::npos) << option << ": " << error;
    ++documented;
  }
  EXPECT_EQ(documented, 26u);
}

}  // namespace
}  // namespace stiffis::hostsim
