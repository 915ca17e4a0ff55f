#include <stiffis/canproto/crc8.h>

#include <array>

namespace stiffis::canproto {
namespace {

constexpr std::uint8_t kPolynomial = 0x1D;
constexpr std::uint8_t kInit = 0xFF;
constexpr std::uint8_t kXorOut = 0xFF;

constexpr std::array<std::uint8_t, 256> make_table() {
  std::array<std::uint8_t, 256> table{};
  for (unsigned byte = 0; byte < 256; ++byte) {
    unsigned crc = byte;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80u) != 0 ? ((crc << 1) ^ kPolynomial) : (crc << 1);
    }
    table[byte] = static_cast<std::uint8_t>(crc & 0xFFu);
  }
  return table;
}

constexpr std::array<std::uint8_t, 256> kTable = make_table();

constexpr std::uint8_t step(std::uint8_t crc, std::uint8_t byte) {
  return kTable[static_cast<std::uint8_t>(crc ^ byte)];
}

}  // namespace

std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> bytes) {
  std::uint8_t crc = kInit;
  for (const std::uint8_t byte : bytes) crc = step(crc, byte);
  return static_cast<std::uint8_t>(crc ^ kXorOut);
}

std::uint8_t frame_crc(const Frame& frame) {
  std::uint8_t crc = kInit;
  crc = step(crc, static_cast<std::uint8_t>(frame.id & 0xFFu));
  crc = step(crc, static_cast<std::uint8_t>((frame.id >> 8) & 0xFFu));
  for (std::size_t i = 0; i < 7; ++i) crc = step(crc, frame.data[i]);
  return static_cast<std::uint8_t>(crc ^ kXorOut);
}

void seal(Frame& frame, std::uint8_t sequence) {
  frame.data[6] = sequence;
  frame.data[7] = frame_crc(frame);
}

}  // namespace stiffis::canproto
