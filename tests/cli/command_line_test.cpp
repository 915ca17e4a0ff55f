// The one command-line parser of `stiffis`, `stiffis-hostsim` and `stiffis-firmware`
// (firmware/hostio/command_line.h) and its number parsers, in-process.
#include "hostio/command_line.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hostio = stiffis::hostio;

namespace {

constexpr hostio::OptionSpec kOptions[] = {
    {"config", "FILE"},
    {"set", "NAME=VALUE", /*repeatable=*/true},
    {"check", ""},
};

hostio::CommandLine parse(std::vector<std::string_view> args) {
  return hostio::parse_command_line(kOptions, args);
}

// "--name=value" for each option and the positionals as "value", in order.
std::vector<std::string> spelled(const hostio::CommandLine& line) {
  std::vector<std::string> out;
  for (const hostio::Argument& a : line.arguments) {
    out.push_back(a.option == nullptr ? a.value
                                      : "--" + std::string(a.option->name) + "=" + a.value);
  }
  return out;
}

TEST(CommandLine, BothValueSpellingsFlagsAndPositionalsInOrder) {
  const auto line = parse({"in.fcl", "--config", "a.conf", "--set=x=1", "--set", "y=-2", "--check",
                           "--set=", "-", "--check"});
  ASSERT_TRUE(line.ok()) << line.error;
  EXPECT_FALSE(line.help);
  const std::vector<std::string> expected{"in.fcl",   "--config=a.conf", "--set=x=1", "--set=y=-2",
                                          "--check=", "--set=",          "-",         "--check="};
  EXPECT_EQ(spelled(line), expected);
  EXPECT_TRUE(line.arguments[1].is("config"));
  EXPECT_FALSE(line.arguments[1].is("set"));
  EXPECT_FALSE(line.arguments[0].is("config"));  // a positional is no option
}

TEST(CommandLine, AValueMayLookLikeAnOption) {
  const auto line = parse({"--config", "--check", "--set", "-3"});
  ASSERT_TRUE(line.ok()) << line.error;
  EXPECT_EQ(spelled(line), (std::vector<std::string>{"--config=--check", "--set=-3"}));
}

TEST(CommandLine, DoubleDashEndsTheOptions) {
  const auto line = parse({"--check", "--", "--config", "--help", "-x"});
  ASSERT_TRUE(line.ok()) << line.error;
  EXPECT_FALSE(line.help);
  EXPECT_EQ(spelled(line), (std::vector<std::string>{"--check=", "--config", "--help", "-x"}));
}

TEST(CommandLine, HelpStopsTheParse) {
  for (std::string_view help : {"--help", "-h"}) {
    const auto line = parse({"--check", help, "--bogus"});
    EXPECT_TRUE(line.ok()) << line.error;
    EXPECT_TRUE(line.help) << help;
    EXPECT_EQ(line.arguments.size(), 1u);
  }
  EXPECT_FALSE(parse({"--config", "--help"}).help);  // the value of --config
}

TEST(CommandLine, UsageErrorsNameTheArgument) {
  EXPECT_EQ(parse({"--bogus"}).error, "unknown flag '--bogus'");
  EXPECT_EQ(parse({"--bogus=3"}).error, "unknown flag '--bogus'");
  EXPECT_EQ(parse({"-x"}).error, "unknown flag '-x'");
  EXPECT_EQ(parse({"--configs", "x"}).error, "unknown flag '--configs'");
  EXPECT_EQ(parse({"--config"}).error, "option '--config' needs a value (FILE)");
  EXPECT_EQ(parse({"--check=yes"}).error, "flag '--check' takes no value");
  EXPECT_EQ(parse({"--config=a", "--config", "b"}).error, "option '--config' given more than once");
  // What came before the error is kept; nothing after it is read.
  const auto line = parse({"p", "--bogus", "q"});
  EXPECT_FALSE(line.ok());
  EXPECT_EQ(spelled(line), (std::vector<std::string>{"p"}));
}

TEST(CommandLine, ArgvSkipsTheProgramName) {
  const char* argv[] = {"prog", "--config=c", "rest"};
  const auto line = hostio::parse_command_line(kOptions, 3, argv);
  ASSERT_TRUE(line.ok()) << line.error;
  EXPECT_EQ(spelled(line), (std::vector<std::string>{"--config=c", "rest"}));
}

TEST(CommandLine, NumbersAreWholeAndStrict) {
  EXPECT_EQ(hostio::to_finite_double(" -2.5e1 ").value(), -25.0);
  EXPECT_EQ(hostio::to_finite_double("+0.5").value(), 0.5);
  for (const char* bad : {"", " ", "++1", "0x10", "nan", "inf", "1e999", "1.5x", "1,5"}) {
    EXPECT_FALSE(hostio::to_finite_double(bad).has_value()) << bad;
  }
  EXPECT_EQ(hostio::to_integer("-7", -10, 10).value(), -7);
  EXPECT_EQ(hostio::to_integer("+10", -10, 10).value(), 10);
  for (const char* bad : {"11", "-11", "1.0", "1e1", "", "9223372036854775808"}) {
    EXPECT_FALSE(hostio::to_integer(bad, -10, 10).has_value()) << bad;
  }
  EXPECT_EQ(hostio::to_unsigned("18446744073709551615", UINT64_MAX).value(), UINT64_MAX);
  EXPECT_EQ(hostio::to_unsigned(" +42", 42).value(), 42u);
  for (const char* bad : {"43", "-1", "-0", "18446744073709551616", "4 2", "", "x"}) {
    EXPECT_FALSE(hostio::to_unsigned(bad, 42).has_value()) << bad;
  }
  EXPECT_EQ(hostio::trim_blanks("\t a b \r"), "a b");
}

}  // namespace
