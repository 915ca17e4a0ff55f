#pragma once
// A classic CAN 2.0A data frame as the codec sees it: 11-bit identifier, DLC, eight data bytes.
// Independent of <linux/can.h> so the codec builds for a microcontroller; firmware/transport
// converts to and from struct can_frame. Extended (29-bit), remote and error frames never reach
// the codec: the transport rejects and counts them.
//
// Cost: none (a trivially copyable value). Memory: fixed size, no heap. Re-entrant (plain
// value; no functions).

#include <array>
#include <cstdint>

namespace stiffis::canproto {

/// Largest 11-bit identifier.
inline constexpr std::uint16_t kMaxStandardId = 0x7FF;
/// Payload bytes of a classic CAN frame.
inline constexpr std::uint8_t kMaxDlc = 8;

/// One classic CAN data frame. Bytes beyond `dlc` are not part of the frame (kept zero by the
/// encoders; the decoders never read them).
struct Frame {
  std::uint16_t id = 0;                      ///< 11-bit identifier (0 .. 0x7FF)
  std::uint8_t dlc = 0;                      ///< data length code, 0 .. 8
  std::array<std::uint8_t, kMaxDlc> data{};  ///< payload; data[i] valid for i < dlc

  friend bool operator==(const Frame&, const Frame&) = default;
};

}  // namespace stiffis::canproto
