#pragma once
// CanSocket: one SocketCAN CAN_RAW socket, done the way a real-time loop needs it.
//
//   transport::CanSocket can;
//   transport::SocketOptions options;            // filters, buffers, backoff
//   options.filter_ids = {...}; options.filter_count = 5;
//   if (can.open("vcan0", options) != transport::OpenStatus::kOk) ...   // start-up
//   ...loop: poll(can.fd(), POLLIN) with a timeout, then
//   while (can.receive(rx) == transport::IoStatus::kOk) handle(rx.frame, rx.kernel_time_ns);
//   (or receive_batch(span) until .drained: up to kMaxBatchFrames frames per syscall)
//   can.send(frame);                            // never blocks
//   can.service(now_monotonic_ns, revents);     // every wake-up: reopens after down/up
//
// What it does: socket(PF_CAN, SOCK_RAW, CAN_RAW), bound to one interface by name; CAN_RAW_FILTER
// with exact-match standard-ID data-frame filters (extended and remote frames never pass);
// CAN_RAW_ERR_FILTER = all error classes, counted per class; kernel receive timestamps through
// SO_TIMESTAMPING (software, plus hardware when the driver gives one), falling back to
// SO_TIMESTAMPNS; SO_RXQ_OVFL drop counts; classic MTU only (CAN FD frames are rejected and
// counted; CAN_RAW_FD_FRAMES stays off); all I/O non-blocking (MSG_DONTWAIT); a full TX queue
// (ENOBUFS/EAGAIN) is counted and reported, never waited for.
//
// Interface down/up: ENETDOWN/ENODEV on receive/send (or a pending socket error seen through
// SO_ERROR after POLLERR) moves the socket to kDown. service() then checks the interface every
// time the backoff expires (starting at reopen_min_backoff_ns, doubling up to
// reopen_max_backoff_ns) and, once the interface is up, opens a fresh socket and installs it
// under the SAME descriptor number with dup3(); fd() stays valid and stable from open() to
// close(), so poll() sets need no update (epoll users re-register when generation() changes).
// Every call is a bounded number of non-blocking syscalls.
//
// Emulators: qemu-user (7.2, the ARM suites' emulator) refuses every SOL_CAN_RAW option and
// SO_RXQ_OVFL with ENOPROTOOPT (a Linux kernel with CAN_RAW never does). Only for that errno,
// open() then runs without the option and says so in missing_options(): the filter is applied
// here to each received frame, exactly as the kernel's would be (a frame it would not have
// delivered is dropped before any counter); error frames and drop counts are absent; a
// LOOPBACK or RECV_OWN_MSGS request other than the kernel's default still fails the open.
//
// Cost: receive() = one recvmsg (+ cmsg walk), receive_batch() = one recvmmsg for up to
// kMaxBatchFrames frames, send() = one send, send_batch() = one sendmmsg per kMaxBatchFrames
// frames (+ one to learn why a partial batch stopped), service() = nothing while up when given
// the caller's poll() revents (one poll otherwise); no heap after open() (and open() itself
// allocates nothing either). Stack: receive_batch() holds kMaxBatchFrames message headers,
// frames and control buffers; sizeof(CanSocket) is a few counters and the interface name.
// Re-entrancy: not thread-safe; one owner thread (the loop). Linux only.

#include <sys/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <stiffis/canproto/frame.h>

struct msghdr;
struct canfd_frame;

namespace stiffis::transport {

/// Largest number of exact-ID receive filters.
inline constexpr int kMaxFilters = 16;
/// Longest interface name (IFNAMSIZ - 1).
inline constexpr int kMaxInterfaceName = 15;

/// Set-up of a socket (copied by open()).
struct SocketOptions {
  std::array<std::uint16_t, kMaxFilters> filter_ids{};  ///< standard IDs to receive
  int filter_count = 0;        ///< used entries of filter_ids; 0 = receive no data frames at all
  bool receive_all = false;    ///< ignore the filter list: receive every standard data frame
  bool receive_errors = true;  ///< enable error frames (CAN_ERR_MASK) and count them
  bool loopback = true;        ///< CAN_RAW_LOOPBACK: other sockets on this host see our frames
  bool receive_own = false;    ///< CAN_RAW_RECV_OWN_MSGS (only for tests)
  /// Socket send buffer request, bytes; 0 = kernel default. SO_SNDBUFFORCE when permitted
  /// (CAP_NET_ADMIN), else SO_SNDBUF, which the kernel caps at net.core.wmem_max; the size
  /// granted is send_buffer_bytes() after open().
  int send_buffer_bytes = 0;
  /// Socket receive buffer request, bytes; 0 = kernel default. SO_RCVBUFFORCE when permitted,
  /// else SO_RCVBUF (capped at net.core.rmem_max); granted: receive_buffer_bytes().
  int receive_buffer_bytes = 0;
  std::int64_t reopen_min_backoff_ns = 10'000'000;     ///< first retry after going down
  std::int64_t reopen_max_backoff_ns = 1'000'000'000;  ///< backoff ceiling
};

/// Result of open().
enum class OpenStatus : std::uint8_t {
  kOk,
  kBadName,             ///< empty or longer than kMaxInterfaceName
  kBadOptions,          ///< filter_count outside 0..kMaxFilters or an ID > 0x7FF
  kNoCanSupport,        ///< socket(PF_CAN) failed: kernel without CAN (EAFNOSUPPORT etc.)
  kNoSuchInterface,     ///< no interface of that name
  kNotCanInterface,     ///< the interface is not a CAN device
  kSocketOptionFailed,  ///< a required setsockopt failed (errno in last_errno())
  kBindFailed,          ///< bind() failed (errno in last_errno())
  kAlreadyOpen,         ///< close() first
};

/// Bits of CanSocket::missing_options(): socket options the kernel (an emulator) refused with
/// ENOPROTOOPT, without which the socket runs.
inline constexpr std::uint8_t kMissingKernelFilter = 1;    ///< CAN_RAW_FILTER: filtered here
inline constexpr std::uint8_t kMissingErrorFrames = 2;     ///< CAN_RAW_ERR_FILTER: none arrive
inline constexpr std::uint8_t kMissingOverflowCounts = 4;  ///< SO_RXQ_OVFL: drops not counted

/// Result of receive()/send().
enum class IoStatus : std::uint8_t {
  kOk,          ///< one frame received / queued
  kWouldBlock,  ///< receive: nothing pending; send: TX queue full (counted, frame dropped)
  kDown,        ///< interface down or socket being reopened: frame not sent / nothing read
  kRejected,    ///< receive: a frame arrived but was not a classic data frame (counted)
  kErrorFrame,  ///< receive: an error frame arrived (counted per class in the counters)
  kError,       ///< any other errno (counted; errno in last_errno())
  kClosed,      ///< open() was never called or close() was
};

/// Largest number of frames send_batch() hands to one sendmmsg() call (longer spans go in
/// chunks of this size).
inline constexpr std::size_t kMaxBatchFrames = 16;

/// Result of send_batch(): the first `queued` frames left; `status` says why the rest did not
/// (kOk when all were queued).
struct BatchResult {
  std::size_t queued = 0;           ///< frames queued, always a prefix of the span
  IoStatus status = IoStatus::kOk;  ///< kOk, kWouldBlock, kDown, kError or kClosed
};

/// Result of receive_batch(): `frames` data frames were written to the front of the span.
struct ReceiveBatch {
  std::size_t frames = 0;    ///< classic data frames delivered (a prefix of the span)
  std::size_t consumed = 0;  ///< frames taken from the queue, incl. rejected and error frames
  bool drained = false;      ///< the kernel had fewer than asked: the queue was empty
  IoStatus status = IoStatus::kOk;  ///< kOk, or why nothing was read (kWouldBlock = empty)
};

/// poll() revents value for service() meaning "not polled": service() then polls itself.
inline constexpr int kReventsUnknown = -1;

/// Link state as the socket sees it.
enum class LinkState : std::uint8_t { kClosed, kUp, kDown };

/// One received data frame. kernel_time_ns is 0 when the kernel did not stamp it: Linux turns
/// stamping on from a workqueue once the first socket asks, so frames in the first moments
/// after the first open on a kernel can arrive unstamped; callers fall back to their own clock.
struct RxFrame {
  canproto::Frame frame{};            ///< the classic frame
  std::int64_t kernel_time_ns = 0;    ///< kernel software RX time, CLOCK_REALTIME (ns); 0: none
  std::int64_t hardware_time_ns = 0;  ///< driver hardware timestamp (ns); 0 when none
};

/// Counters per cause (uint32, wrap after 2^32). Error-frame classes follow linux/can/error.h.
struct TransportCounters {
  std::uint32_t rx_frames = 0;             ///< classic data frames delivered by receive()
  std::uint32_t rx_overflow_drops = 0;     ///< frames the kernel dropped (SO_RXQ_OVFL increments)
  std::uint32_t rx_rejected_fd = 0;        ///< CAN FD frames (rejected: classic only)
  std::uint32_t rx_rejected_other = 0;     ///< extended, remote or short/odd-sized reads
  std::uint32_t rx_error_frames = 0;       ///< error frames of any class
  std::uint32_t err_tx_timeout = 0;        ///< CAN_ERR_TX_TIMEOUT
  std::uint32_t err_lost_arbitration = 0;  ///< CAN_ERR_LOSTARB
  std::uint32_t err_controller = 0;        ///< CAN_ERR_CRTL (incl. controller RX/TX overflow)
  std::uint32_t err_protocol = 0;          ///< CAN_ERR_PROT (bit/form/stuff errors)
  std::uint32_t err_transceiver = 0;       ///< CAN_ERR_TRX
  std::uint32_t err_no_ack = 0;            ///< CAN_ERR_ACK
  std::uint32_t err_bus_off = 0;           ///< CAN_ERR_BUSOFF
  std::uint32_t err_bus_error = 0;         ///< CAN_ERR_BUSERROR
  std::uint32_t err_restarted = 0;         ///< CAN_ERR_RESTARTED
  std::uint32_t rx_errors = 0;             ///< recvmsg failures other than EAGAIN/ENETDOWN
  std::uint32_t tx_frames = 0;             ///< frames queued by send()
  std::uint32_t tx_queue_full = 0;         ///< ENOBUFS or EAGAIN: frame dropped, loop not blocked
  std::uint32_t tx_while_down = 0;         ///< send() while kDown: frame dropped
  std::uint32_t tx_errors = 0;             ///< other send failures
  std::uint32_t link_down_events = 0;      ///< transitions kUp -> kDown
  std::uint32_t reopen_attempts = 0;       ///< reopen tries (interface checked and found up)
  std::uint32_t reopens = 0;               ///< successful reopens
};

class CanSocket {
 public:
  CanSocket() = default;
  ~CanSocket();
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;

  /// Open and bind to `interface` (e.g. "vcan0"). Non-blocking syscalls only; no heap.
  [[nodiscard]] OpenStatus open(std::string_view interface, const SocketOptions& options);
  /// Close the socket (fd() becomes -1). Idempotent.
  void close();

  /// Receive one pending frame without blocking. kOk fills `out`; kErrorFrame/kRejected mean a
  /// frame was consumed and counted (call again); kWouldBlock: queue empty.
  [[nodiscard]] IoStatus receive(RxFrame& out);
  /// Receive up to min(out.size(), kMaxBatchFrames) pending frames with one recvmmsg(), without
  /// blocking. Rejected and error frames are counted (as by receive()) and skipped; the data
  /// frames fill the front of `out` in arrival order.
  [[nodiscard]] ReceiveBatch receive_batch(std::span<RxFrame> out);
  /// Queue one frame without blocking. dlc must be <= 8 and id <= 0x7FF (else kError).
  [[nodiscard]] IoStatus send(const canproto::Frame& frame);
  /// Queue `frames` in order with sendmmsg() (one syscall per kMaxBatchFrames when the kernel
  /// takes them all), never blocking, so that the frames of one sample leave back to back. Each
  /// frame is counted exactly as send() counts it: tx_frames for the queued prefix, the cause
  /// (tx_queue_full, tx_while_down, tx_errors) once for every frame of the refused rest; a link
  /// found gone moves the socket to kDown as send() does. A frame with dlc > 8 or id > 0x7FF
  /// refuses the whole span before any syscall (kError, tx_errors per frame).
  [[nodiscard]] BatchResult send_batch(std::span<const canproto::Frame> frames);
  /// Housekeeping, call every loop wake-up: after POLLERR reads SO_ERROR; while kDown, retries
  /// the reopen when the backoff has expired. `now_ns`: CLOCK_MONOTONIC; `poll_revents`: the
  /// caller's poll() revents for fd() this wake-up (kReventsUnknown: polls itself). Never blocks.
  void service(std::int64_t now_ns, int poll_revents = kReventsUnknown);

  /// The descriptor to poll for POLLIN/POLLERR; stable from open() to close(); -1 when closed.
  [[nodiscard]] int fd() const { return fd_; }
  /// Incremented on every successful (re)open; epoll users re-register when it changes.
  [[nodiscard]] std::uint32_t generation() const { return generation_; }
  /// Link state as last observed.
  [[nodiscard]] LinkState state() const { return state_; }
  /// Counters since open() (kept across reopens; reset by reset_counters()).
  [[nodiscard]] const TransportCounters& counters() const { return counters_; }
  /// Zero the counters.
  void reset_counters() { counters_ = {}; }
  /// errno of the last failed syscall (0 if none).
  [[nodiscard]] int last_errno() const { return last_errno_; }
  /// True when kernel software receive timestamps are active (SO_TIMESTAMPING or NS fallback).
  [[nodiscard]] bool has_kernel_timestamps() const { return timestamps_; }
  /// kMissing* bits of the options the last (re)open ran without (0 on a real kernel).
  [[nodiscard]] std::uint8_t missing_options() const { return missing_options_; }
  /// Receive buffer the kernel granted (getsockopt SO_RCVBUF: twice the payload asked, as the
  /// kernel books its own overhead), bytes; refreshed on every (re)open.
  [[nodiscard]] int receive_buffer_bytes() const { return receive_buffer_bytes_; }
  /// Send buffer the kernel granted (SO_SNDBUF), bytes.
  [[nodiscard]] int send_buffer_bytes() const { return send_buffer_bytes_; }
  /// The interface name given to open() (NUL-terminated).
  [[nodiscard]] const char* interface_name() const { return name_.data(); }

 private:
  int open_socket(int& out_fd);
  IoStatus receive_failed(int err);
  IoStatus take(msghdr& msg, const canfd_frame& frame, ssize_t bytes, RxFrame& out);
  void go_down(int err);
  void note_overflow(std::uint32_t dropped_total);
  void count_error_frame(std::uint32_t can_id);
  [[nodiscard]] bool passes_filter(std::uint32_t can_id) const;

  SocketOptions options_{};
  TransportCounters counters_{};
  std::array<char, kMaxInterfaceName + 1> name_{};
  std::int64_t next_retry_ns_ = 0;
  std::int64_t backoff_ns_ = 0;
  std::uint32_t generation_ = 0;
  std::uint32_t last_overflow_total_ = 0;
  int fd_ = -1;
  int last_errno_ = 0;
  int receive_buffer_bytes_ = 0;
  int send_buffer_bytes_ = 0;
  LinkState state_ = LinkState::kClosed;
  std::uint8_t missing_options_ = 0;
  bool timestamps_ = false;
  bool timestamping_api_ = false;  // SO_TIMESTAMPING (true) or SO_TIMESTAMPNS (false)
};

/// Static name of an OpenStatus / IoStatus / LinkState.
[[nodiscard]] const char* to_string(OpenStatus status);
[[nodiscard]] const char* to_string(IoStatus status);
[[nodiscard]] const char* to_string(LinkState state);

}  // namespace stiffis::transport
