#pragma once
// Where the node publishes its frames, passed in: a CAN socket in the firmware, a transmit
// mailbox on a microcontroller, a buffer in tests. The node owns no driver.
//
// Contract for implementations: send() must not block and must not allocate in the cycle; it
// queues a prefix of `frames` in order and returns its length (0 .. frames.size()), counting
// itself why the rest was dropped. One thread per sink at a time (the node calls it only from
// the thread that owns the node object). The frames are the caller's: copy, do not keep.

#include <cstddef>
#include <span>

#include <stiffis/canproto/frame.h>

namespace stiffis::node {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Queue `frames` in order without blocking; returns how many were queued (always a prefix).
  virtual std::size_t send(std::span<const canproto::Frame> frames) = 0;
};

}  // namespace stiffis::node
