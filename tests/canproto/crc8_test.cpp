// CRC-8 SAE J1850: the published check value, the AUTOSAR CRC-library vectors, a bitwise
// reference (independent of the table), and the frame CRC's byte order.
#include <stiffis/canproto/crc8.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace stiffis::canproto {
namespace {

std::uint8_t bitwise_reference(const std::vector<std::uint8_t>& bytes) {
  unsigned crc = 0xFF;
  for (const std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i)
      crc = (crc & 0x80u) ? ((crc << 1) ^ 0x1Du) & 0xFFu : (crc << 1) & 0xFFu;
  }
  return static_cast<std::uint8_t>(crc ^ 0xFFu);
}

TEST(Crc8, CheckValueOf123456789Is0x4B) {
  const std::array<std::uint8_t, 9> ascii{'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8_sae_j1850(ascii), 0x4B);
}

TEST(Crc8, AutosarVectors) {
  struct Vector {
    std::vector<std::uint8_t> bytes;
    std::uint8_t crc;
  };
  const std::vector<Vector> vectors = {
      {{0x00, 0x00, 0x00, 0x00}, 0x59},
      {{0xF2, 0x01, 0x83}, 0x37},
      {{0x0F, 0xAA, 0x00, 0x55}, 0x79},
      {{0x00, 0xFF, 0x55, 0x11}, 0xB8},
      {{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}, 0xCB},
      {{0x92, 0x6B, 0x55}, 0x8C},
      {{0xFF, 0xFF, 0xFF, 0xFF}, 0x74},
  };
  for (const auto& v : vectors) EXPECT_EQ(crc8_sae_j1850(v.bytes), v.crc);
}

TEST(Crc8, EmptyInputIsInitXorOut) {
  EXPECT_EQ(crc8_sae_j1850({}), 0x00);
}

TEST(Crc8, TableMatchesBitwiseReferenceOnRandomInput) {
  std::mt19937 rng(12345);
  for (int n = 0; n < 2000; ++n) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(rng() % 16));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    ASSERT_EQ(crc8_sae_j1850(bytes), bitwise_reference(bytes));
  }
}

TEST(Crc8, FrameCrcCoversIdLowHighThenBytes0To6) {
  Frame f;
  f.id = 0x110;
  f.dlc = 8;
  f.data = {1, 2, 3, 4, 5, 6, 7, 0xEE};
  EXPECT_EQ(frame_crc(f), 0x73);  // crc(10 01 01 02 03 04 05 06 07), computed independently
  EXPECT_EQ(frame_crc(f), bitwise_reference({0x10, 0x01, 1, 2, 3, 4, 5, 6, 7}));
  f.data[7] = 0x00;  // byte 7 is not covered
  EXPECT_EQ(frame_crc(f), 0x73);
  f.dlc = 3;  // nor is the DLC
  EXPECT_EQ(frame_crc(f), 0x73);
  Frame g;
  g.id = 0x190;
  EXPECT_EQ(frame_crc(g), 0xCD);
}

TEST(Crc8, FrameCrcSeesTheIdAndEveryCoveredByte) {
  Frame f;
  f.id = 0x110;
  f.dlc = 8;
  const std::uint8_t base = frame_crc(f);
  for (std::size_t byte = 0; byte < 7; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Frame g = f;
      g.data[byte] = static_cast<std::uint8_t>(g.data[byte] ^ (1u << bit));
      EXPECT_NE(frame_crc(g), base) << "byte " << byte << " bit " << bit;
    }
  }
  for (int bit = 0; bit < 11; ++bit) {
    Frame g = f;
    g.id = static_cast<std::uint16_t>(g.id ^ (1u << bit));
    EXPECT_NE(frame_crc(g), base) << "id bit " << bit;
  }
}

TEST(Crc8, SealWritesSequenceAndCrc) {
  Frame f;
  f.id = 0x123;
  f.dlc = 8;
  f.data = {9, 8, 7, 6, 5, 4, 0, 0};
  seal(f, 0xA5);
  EXPECT_EQ(f.data[6], 0xA5);
  EXPECT_EQ(f.data[7], bitwise_reference({0x23, 0x01, 9, 8, 7, 6, 5, 4, 0xA5}));
}

}  // namespace
}  // namespace stiffis::canproto
