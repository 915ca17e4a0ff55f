#pragma once
// The simulator's receiving socket: CAN_RAW with exact-ID filters (or everything), kernel
// receive timestamps (SO_TIMESTAMPNS) and SO_RXQ_OVFL drop counts, read up to 64 frames per
// recvmmsg() call. The firmware's transport::CanSocket reads one frame per syscall, which is
// right for a loop answering each frame at once; the simulator instead must never fall behind
// the bus (a frame it misses makes its mirror of the firmware's view wrong), and under user-mode
// Linux every syscall costs tens of microseconds, so it reads in batches into a large buffer.
// A link going down and up needs nothing: the socket stays bound to the interface index.

#include <cstdint>
#include <span>
#include <string>

#include <stiffis/canproto/frame.h>

namespace stiffis::hostsim {

/// One received frame with its kernel timestamp (CLOCK_REALTIME, ns; 0 when none).
struct BusFrame {
  canproto::Frame frame{};
  std::int64_t kernel_time_ns = 0;
};

class BusListener {
 public:
  BusListener() = default;
  ~BusListener();
  BusListener(const BusListener&) = delete;
  BusListener& operator=(const BusListener&) = delete;

  /// Bind to `interface`; receive `ids` only (empty: every standard data frame). False with
  /// `error` on failure.
  bool open(const std::string& interface, std::span<const std::uint16_t> ids, std::string& error);
  /// Wait up to `timeout_ms` for frames, then read what is queued, at most out.size() frames.
  /// Returns the number read (0 on timeout). Error frames, extended and remote frames are
  /// skipped.
  std::size_t read(std::span<BusFrame> out, int timeout_ms);
  /// Frames the kernel dropped because our queue was full (SO_RXQ_OVFL, since open()).
  [[nodiscard]] std::uint32_t overflow_drops() const { return overflow_total_ - overflow_base_; }
  /// Receive errors other than "nothing queued" (e.g. ENETDOWN while the link is down).
  [[nodiscard]] std::uint32_t errors() const { return errors_; }
  /// The receive buffer the kernel granted, bytes.
  [[nodiscard]] int buffer_bytes() const { return buffer_bytes_; }

 private:
  int fd_ = -1;
  std::uint32_t overflow_total_ = 0;
  std::uint32_t overflow_base_ = 0;
  bool overflow_seen_ = false;
  std::uint32_t errors_ = 0;
  int buffer_bytes_ = 0;
};

}  // namespace stiffis::hostsim
