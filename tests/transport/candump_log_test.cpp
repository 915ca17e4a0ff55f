// The candump -l line format: parse/format round trips, candump's own spelling, and a precise
// refusal for every kind of line the protocol does not use.
#include <stiffis/transport/candump_log.h>

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>

#include "allocation_counter.h"

namespace stiffis::transport {
namespace {

TEST(CandumpLog, ParsesCandumpsOwnLine) {
  CandumpRecord r;
  ASSERT_EQ(parse_candump_line("(1700000000.123456) vcan0 110#0102030405060708\n", r),
            CandumpParse::kOk);
  EXPECT_EQ(r.time_us, 1'700'000'000'123'456);
  EXPECT_STREQ(r.interface.data(), "vcan0");
  EXPECT_EQ(r.frame.id, 0x110);
  EXPECT_EQ(r.frame.dlc, 8);
  EXPECT_EQ(r.frame.data, (std::array<std::uint8_t, 8>{1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(CandumpLog, ShortAndEmptyPayloadsAndLowerCase) {
  CandumpRecord r;
  ASSERT_EQ(parse_candump_line("(0.000001) can0 7ff#abCD\r\n", r), CandumpParse::kOk);
  EXPECT_EQ(r.time_us, 1);
  EXPECT_EQ(r.frame.id, 0x7FF);
  EXPECT_EQ(r.frame.dlc, 2);
  EXPECT_EQ(r.frame.data[0], 0xAB);
  EXPECT_EQ(r.frame.data[1], 0xCD);
  EXPECT_EQ(r.frame.data[2], 0);
  ASSERT_EQ(parse_candump_line("(12.500000) x 000#", r), CandumpParse::kOk);
  EXPECT_EQ(r.frame.dlc, 0);
  EXPECT_EQ(r.time_us, 12'500'000);
}

TEST(CandumpLog, RefusesWhatTheProtocolDoesNotUse) {
  CandumpRecord r;
  r.time_us = 42;
  struct Case {
    const char* line;
    CandumpParse expected;
  };
  const Case cases[] = {
      {"", CandumpParse::kEmpty},
      {"   \n", CandumpParse::kEmpty},
      {"1700000000.123456 vcan0 110#00", CandumpParse::kBadTimestamp},
      {"(1700000000.12345) vcan0 110#00", CandumpParse::kBadTimestamp},
      {"(1700000000.1234567) vcan0 110#00", CandumpParse::kBadTimestamp},
      {"(.123456) vcan0 110#00", CandumpParse::kBadTimestamp},
      {"(99999999999999999999.000000) vcan0 110#00", CandumpParse::kBadTimestamp},
      {"(1.000000)vcan0 110#00", CandumpParse::kBadInterface},
      {"(1.000000) averyveryverylongname 110#00", CandumpParse::kBadInterface},
      {"(1.000000) vcan0", CandumpParse::kBadInterface},
      {"(1.000000) vcan0 800#00", CandumpParse::kBadId},
      {"(1.000000) vcan0 11#00", CandumpParse::kBadId},
      {"(1.000000) vcan0 11G#00", CandumpParse::kBadId},
      {"(1.000000) vcan0 110 00", CandumpParse::kBadId},
      {"(1.000000) vcan0 12345678#00", CandumpParse::kExtendedId},
      {"(1.000000) vcan0 20000004#0004000000000000", CandumpParse::kErrorFrame},
      {"(1.000000) vcan0 110#R", CandumpParse::kRemoteFrame},
      {"(1.000000) vcan0 110##10011", CandumpParse::kFdFrame},
      {"(1.000000) vcan0 110#0", CandumpParse::kBadData},
      {"(1.000000) vcan0 110#0g", CandumpParse::kBadData},
      {"(1.000000) vcan0 110#010203040506070809", CandumpParse::kBadData},
      {"(1.000000) vcan0 110#0102 extra", CandumpParse::kTrailingGarbage},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(parse_candump_line(c.line, r), c.expected) << c.line;
    EXPECT_STRNE(to_string(c.expected), "?");
  }
  EXPECT_EQ(r.time_us, 42);  // untouched by every refusal
}

TEST(CandumpLog, FormatsLikeCandump) {
  CandumpRecord r;
  r.time_us = 1'700'000'000'000'042;
  r.interface = {'v', 'c', 'a', 'n', '0'};
  r.frame.id = 0x19;
  r.frame.dlc = 3;
  r.frame.data = {0xAB, 0x01, 0xFF};
  std::array<char, kMaxCandumpLine + 1> buffer{};
  const std::size_t n = format_candump_line(r, buffer);
  EXPECT_EQ(std::string(buffer.data(), n), "(1700000000.000042) vcan0 019#AB01FF");
  std::array<char, kMaxCandumpLine> too_small{};
  EXPECT_EQ(format_candump_line(r, too_small), 0u);
  r.frame.id = 0x800;
  EXPECT_EQ(format_candump_line(r, buffer), 0u);
}

TEST(CandumpLog, RandomRoundTripsWithoutHeap) {
  std::mt19937 rng(3);
  std::array<char, kMaxCandumpLine + 1> buffer{};
  std::size_t longest = 0;
  stiffis::test::AllocationScope scope;
  for (int n = 0; n < 5000; ++n) {
    CandumpRecord r;
    r.time_us = static_cast<std::int64_t>(rng()) * 1000 + static_cast<std::int64_t>(rng() % 1000);
    const std::size_t name_length = 1 + rng() % 15;
    for (std::size_t k = 0; k < name_length; ++k) {
      r.interface[k] = static_cast<char>('a' + rng() % 26);
    }
    r.frame.id = static_cast<std::uint16_t>(rng() % 0x800);
    r.frame.dlc = static_cast<std::uint8_t>(rng() % 9);
    for (std::size_t k = 0; k < r.frame.dlc; ++k)
      r.frame.data[k] = static_cast<std::uint8_t>(rng());
    const std::size_t length = format_candump_line(r, buffer);
    ASSERT_GT(length, 0u);
    longest = std::max(longest, length);
    CandumpRecord back;
    ASSERT_EQ(parse_candump_line(std::string_view(buffer.data(), length), back), CandumpParse::kOk)
        << buffer.data();
    EXPECT_EQ(back.time_us, r.time_us);
    EXPECT_EQ(back.interface, r.interface);
    EXPECT_EQ(back.frame, r.frame);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_LE(longest, kMaxCandumpLine);
}

}  // namespace
}  // namespace stiffis::transport
