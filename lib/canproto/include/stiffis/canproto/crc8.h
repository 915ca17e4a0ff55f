#pragma once
// CRC-8 SAE J1850 (poly 0x1D, init 0xFF, final XOR 0xFF, no reflection; check value 0x4B for
// ASCII "123456789") and the protocol's frame CRC, which covers the 11-bit ID as two bytes
// (low, high) followed by data bytes 0..6; the result goes into byte 7.
//
// Cost: table-driven, O(n) in the bytes covered (9 for a frame). Memory: one 256-entry constant
// table (read-only data), no heap. Errors: none (every input has a CRC). Re-entrant.

#include <cstddef>
#include <cstdint>
#include <span>

#include <stiffis/canproto/frame.h>

namespace stiffis::canproto {

/// CRC-8 SAE J1850 of `bytes`.
[[nodiscard]] std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> bytes);

/// The protocol CRC of `frame`: over {id & 0xFF, id >> 8, data[0..6]}. Ignores dlc and data[7].
[[nodiscard]] std::uint8_t frame_crc(const Frame& frame);

/// Write `sequence` into byte 6 and the frame CRC into byte 7 (dlc is left as is). Used by the
/// encoders, and by fault injection after editing a frame.
void seal(Frame& frame, std::uint8_t sequence);

}  // namespace stiffis::canproto
